seed: 11441007347287525443
experiment_seed: 2002
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 4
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
iterations: 28365
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 168560.4650815365
energy: 24458.12485187501
energy_per_spring: 0.041538934870711634
max_force: 0.5808978888370004
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 5.809e-01."
wall_seconds: 274.381665461
timing:
  network_build_seconds: 0.020628279
  preprocessor_seconds: 0.012745245
  evaluation_seconds: 79.49423758199978
  line_search_seconds: 0
  minimizer_other_seconds: 194.84462613700023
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
