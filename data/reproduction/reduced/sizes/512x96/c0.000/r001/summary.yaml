seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 1
lx: 512
ly: 96
vacancies: 0
discarded_nodes: 0
nodes: 49152
free_nodes: 48640
springs: 146432
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28455
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 41872.31524055708
energy: 6001.0881087530715
energy_per_spring: 0.04098208116226693
max_force: 0.13642520399326316
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.364e-01."
wall_seconds: 47.765714779
timing:
  network_build_seconds: 0.003973002
  preprocessor_seconds: 0.010217547
  evaluation_seconds: 15.644895913999974
  line_search_seconds: 0
  minimizer_other_seconds: 32.108333540000025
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
