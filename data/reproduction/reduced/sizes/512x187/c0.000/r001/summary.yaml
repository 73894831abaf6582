seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 1
lx: 512
ly: 187
vacancies: 0
discarded_nodes: 0
nodes: 95744
free_nodes: 95232
springs: 286208
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28577
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 80990.32474554422
energy: 11609.109670431682
energy_per_spring: 0.04056179306808923
max_force: 0.9787342177706487
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 9.787e-01."
wall_seconds: 111.495504248
timing:
  network_build_seconds: 0.007765704
  preprocessor_seconds: 0.008700827
  evaluation_seconds: 32.96542677100023
  line_search_seconds: 0
  minimizer_other_seconds: 78.51288925599977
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
