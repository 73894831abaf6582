seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 2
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
iterations: 28650
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 42114.37642508996
energy: 5993.905701250728
energy_per_spring: 0.04093303172292073
max_force: 0.18808087490126885
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.881e-01."
wall_seconds: 58.800060731
timing:
  network_build_seconds: 0.00353192
  preprocessor_seconds: 0.00226989
  evaluation_seconds: 22.142667900000067
  line_search_seconds: 0
  minimizer_other_seconds: 36.65260130499993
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
