seed: 2127501504209119151
experiment_seed: 2002
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 5
lx: 256
ly: 192
vacancies: 0
discarded_nodes: 0
nodes: 49152
free_nodes: 48896
springs: 146944
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28872
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 41787.661520739064
energy: 5907.41567486206
energy_per_spring: 0.0402018161671253
max_force: 0.2745953159711625
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.746e-01."
wall_seconds: 56.107253226
timing:
  network_build_seconds: 0.003612713
  preprocessor_seconds: 0.0023333
  evaluation_seconds: 18.710370775000086
  line_search_seconds: 0
  minimizer_other_seconds: 37.391282690999915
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
