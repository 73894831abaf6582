seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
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
wall_seconds: 9.114403912
timing:
  network_build_seconds: 0.001623702
  preprocessor_seconds: 0.000809336
  evaluation_seconds: 3.4567590530000016
  line_search_seconds: 0
  minimizer_other_seconds: 5.656043848999999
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
