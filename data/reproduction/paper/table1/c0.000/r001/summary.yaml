seed: 3522253452807945413
experiment_seed: 2002
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 1
lx: 1024
ly: 768
vacancies: 0
discarded_nodes: 0
nodes: 786432
free_nodes: 785408
springs: 2357248
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 29240
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 672382.2417630447
energy: 98438.32789636521
energy_per_spring: 0.041759852122629955
max_force: 1.1881897682562697
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.188e+00."
wall_seconds: 1307.681879156
timing:
  network_build_seconds: 0.307242462
  preprocessor_seconds: 0.913143738
  evaluation_seconds: 396.2486801900001
  line_search_seconds: 0
  minimizer_other_seconds: 910.352734429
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
