seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 2
lx: 256
ly: 96
vacancies: 0
discarded_nodes: 0
nodes: 24576
free_nodes: 24320
springs: 73216
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28075
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20912.600385625043
energy: 2955.7882203249055
energy_per_spring: 0.04037079627847609
max_force: 0.009943762377371157
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 9.944e-03."
wall_seconds: 26.934827949
timing:
  network_build_seconds: 0.00186127
  preprocessor_seconds: 0.001212206
  evaluation_seconds: 10.755849679000068
  line_search_seconds: 0
  minimizer_other_seconds: 16.176350062999933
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
