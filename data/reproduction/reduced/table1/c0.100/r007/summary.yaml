seed: 14271065142136034487
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.1
realization: 7
lx: 256
ly: 192
vacancies: 4915
discarded_nodes: 1
nodes: 44236
free_nodes: 44008
springs: 118989
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28660
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 33201.95738321697
energy: 3826.1696652324936
energy_per_spring: 0.03215565863426446
max_force: 0.1884140462060733
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.884e-01."
wall_seconds: 37.036572311
timing:
  network_build_seconds: 0.00370707
  preprocessor_seconds: 0.001826875
  evaluation_seconds: 10.205724656000069
  line_search_seconds: 0
  minimizer_other_seconds: 26.82733849799993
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
