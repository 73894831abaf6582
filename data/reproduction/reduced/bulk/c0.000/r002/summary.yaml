seed: 8840986381651497845
experiment_seed: 2002
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 2
lx: 512
ly: 384
vacancies: 0
discarded_nodes: 0
nodes: 196608
free_nodes: 196096
springs: 588800
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28734
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 167318.70841219256
energy: 24423.47548173092
energy_per_spring: 0.041480087435004954
max_force: 0.3684430307179727
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.684e-01."
wall_seconds: 389.245525366
timing:
  network_build_seconds: 0.020993307
  preprocessor_seconds: 0.033313088
  evaluation_seconds: 134.366403179
  line_search_seconds: 0
  minimizer_other_seconds: 254.810970513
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
