seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 2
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
iterations: 28324
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 17510.3490007705
energy: 2471.1941707300325
energy_per_spring: 0.04038954907704682
max_force: 0.0501795680629179
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 5.018e-02."
wall_seconds: 20.999039497
timing:
  network_build_seconds: 0.00152698
  preprocessor_seconds: 0.002925788
  evaluation_seconds: 8.365651457999991
  line_search_seconds: 0
  minimizer_other_seconds: 12.629452820000008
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
