seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 1
lx: 256
ly: 160
vacancies: 0
discarded_nodes: 0
nodes: 40960
free_nodes: 40704
springs: 122368
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28539
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 34928.881656446305
energy: 4985.0407708671255
energy_per_spring: 0.04073810776401613
max_force: 0.3065766103159824
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.066e-01."
wall_seconds: 61.662030088
timing:
  network_build_seconds: 0.004104781
  preprocessor_seconds: 0.002905319
  evaluation_seconds: 29.0729027360001
  line_search_seconds: 0
  minimizer_other_seconds: 32.5824176699999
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
