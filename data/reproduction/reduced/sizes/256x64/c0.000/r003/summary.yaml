seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 3
lx: 256
ly: 64
vacancies: 0
discarded_nodes: 0
nodes: 16384
free_nodes: 16128
springs: 48640
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 15576
restarts: 0
evaluations: 16190
gradient_evaluations: 16190
initial_energy: 13545.598731810345
energy: 1965.1774003169496
energy_per_spring: 0.04040249589467413
max_force: 9.031862978486904e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.032e-07 < 1.0e-06."
wall_seconds: 12.290346541
timing:
  network_build_seconds: 0.001717169
  preprocessor_seconds: 0.000825337
  evaluation_seconds: 5.918203639999951
  line_search_seconds: 0
  minimizer_other_seconds: 6.370482481000049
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
