seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 0
lx: 256
ly: 94
vacancies: 0
discarded_nodes: 0
nodes: 24064
free_nodes: 23808
springs: 71680
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28720
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20346.693595382363
energy: 2898.2400177647864
energy_per_spring: 0.04043303596212035
max_force: 0.00029880600877191243
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.988e-04."
wall_seconds: 28.624312583
timing:
  network_build_seconds: 0.007096843
  preprocessor_seconds: 0.023531183
  evaluation_seconds: 11.518904254
  line_search_seconds: 0
  minimizer_other_seconds: 17.080583085999997
  postprocessor_seconds: 0
preconditioner:
  warmup_iterations: 0
  factorizations: 0
  full_factorizations: 0
  factor_nonzeros: 0
  factorization_seconds: 0
  solve_seconds: 0
  floppy_nodes: -1
  rigidity_seconds: 0
  refreshes:
    []
