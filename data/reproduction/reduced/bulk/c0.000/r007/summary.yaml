seed: 8935270633676808458
experiment_seed: 2002
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 7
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
iterations: 28539
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 168301.26155777083
energy: 24539.52146058176
energy_per_spring: 0.04167717639365109
max_force: 3.7596902449589282
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.760e+00."
wall_seconds: 271.531512577
timing:
  network_build_seconds: 0.02233622
  preprocessor_seconds: 0.015056382
  evaluation_seconds: 74.99486050799948
  line_search_seconds: 0
  minimizer_other_seconds: 196.49260181200054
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
