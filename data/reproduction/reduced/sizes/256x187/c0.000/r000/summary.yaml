seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 0
lx: 256
ly: 187
vacancies: 0
discarded_nodes: 0
nodes: 47872
free_nodes: 47616
springs: 143104
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28521
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 41324.98034023206
energy: 5786.459173678383
energy_per_spring: 0.04043534194486795
max_force: 0.30022541151909105
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.002e-01."
wall_seconds: 50.856360562
timing:
  network_build_seconds: 0.018281614
  preprocessor_seconds: 0.048594255
  evaluation_seconds: 17.300010537000087
  line_search_seconds: 0
  minimizer_other_seconds: 33.505120490999914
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
