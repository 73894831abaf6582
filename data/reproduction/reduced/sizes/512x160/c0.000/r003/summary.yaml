seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 3
lx: 512
ly: 160
vacancies: 0
discarded_nodes: 0
nodes: 81920
free_nodes: 81408
springs: 244736
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 29055
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 70040.52074309059
energy: 9891.177512748309
energy_per_spring: 0.040415703095369335
max_force: 0.38630078347279795
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.863e-01."
wall_seconds: 107.289140047
timing:
  network_build_seconds: 0.008164186
  preprocessor_seconds: 0.007712985
  evaluation_seconds: 37.23175229400008
  line_search_seconds: 0
  minimizer_other_seconds: 70.03999757999992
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
