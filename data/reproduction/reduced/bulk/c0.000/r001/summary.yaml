seed: 3522253452807945413
experiment_seed: 2002
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 1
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
iterations: 28941
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 168281.2307961081
energy: 24050.16566386467
energy_per_spring: 0.040846069401944074
max_force: 0.8626419370226818
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 8.626e-01."
wall_seconds: 287.831153873
timing:
  network_build_seconds: 0.018351977
  preprocessor_seconds: 0.017091509
  evaluation_seconds: 90.18123854699996
  line_search_seconds: 0
  minimizer_other_seconds: 197.60194722100005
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
