seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 1
lx: 128
ly: 160
vacancies: 0
discarded_nodes: 0
nodes: 20480
free_nodes: 20352
springs: 61184
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28495
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 17209.044423253858
energy: 2446.1376036144106
energy_per_spring: 0.039980020979576536
max_force: 0.006868067864656602
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 6.868e-03."
wall_seconds: 23.794906263
timing:
  network_build_seconds: 0.00157469
  preprocessor_seconds: 0.000998732
  evaluation_seconds: 11.249818241000074
  line_search_seconds: 0
  minimizer_other_seconds: 12.543295992999926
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
