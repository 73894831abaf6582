seed: 942532456976989697
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.49
realization: 3
lx: 256
ly: 192
vacancies: 24084
discarded_nodes: 4022
nodes: 21046
free_nodes: 20919
springs: 33513
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28101
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 9258.649422716488
energy: 416.96960650154045
energy_per_spring: 0.012442025676649076
max_force: 0.0001002696922618076
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.003e-04."
wall_seconds: 17.920272003
timing:
  network_build_seconds: 0.004291813
  preprocessor_seconds: 0.001311443
  evaluation_seconds: 5.511225718000019
  line_search_seconds: 0
  minimizer_other_seconds: 12.40705922699998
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
