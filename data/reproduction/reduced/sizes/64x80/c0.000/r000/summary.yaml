seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 0
lx: 64
ly: 80
vacancies: 0
discarded_nodes: 0
nodes: 5120
free_nodes: 5056
springs: 15232
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 17931
restarts: 0
evaluations: 18671
gradient_evaluations: 18671
initial_energy: 4465.1783467465975
energy: 611.9807516109694
energy_per_spring: 0.04017730774756889
max_force: 8.624953772989885e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 8.625e-07 < 1.0e-06."
wall_seconds: 3.375692832
timing:
  network_build_seconds: 0.001547158
  preprocessor_seconds: 0.004924857
  evaluation_seconds: 1.5536470800000037
  line_search_seconds: 0
  minimizer_other_seconds: 1.8165817889999962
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
