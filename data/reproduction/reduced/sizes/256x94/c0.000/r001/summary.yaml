seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 1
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
iterations: 28556
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20227.72039023534
energy: 2913.255767818817
energy_per_spring: 0.040642519082293764
max_force: 0.0013782876545926637
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.378e-03."
wall_seconds: 27.418709341
timing:
  network_build_seconds: 0.002016192
  preprocessor_seconds: 0.006024962
  evaluation_seconds: 11.573850739000054
  line_search_seconds: 0
  minimizer_other_seconds: 15.837845786999946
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
