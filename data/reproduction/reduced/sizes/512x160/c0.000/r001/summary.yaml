seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 1
lx: 512
ly: 160
vacancies: 0
discarded_nodes: 0
nodes: 81920
free_nodes: 81408
springs: 244736
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28436
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 69236.80554779441
energy: 9946.911716043986
energy_per_spring: 0.040643435032214244
max_force: 0.7193055360314515
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 7.193e-01."
wall_seconds: 115.551827454
timing:
  network_build_seconds: 0.018379979
  preprocessor_seconds: 0.015906835
  evaluation_seconds: 40.63450974199984
  line_search_seconds: 0
  minimizer_other_seconds: 74.89545711000017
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
