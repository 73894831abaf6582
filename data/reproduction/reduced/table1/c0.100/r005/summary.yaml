seed: 7969372111450965147
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.1
realization: 5
lx: 256
ly: 192
vacancies: 4915
discarded_nodes: 0
nodes: 44237
free_nodes: 44004
springs: 119059
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28804
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 33519.1403085712
energy: 3834.791285825367
energy_per_spring: 0.03220916760451009
max_force: 0.25233403074434246
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.523e-01."
wall_seconds: 43.285001704
timing:
  network_build_seconds: 0.003694517
  preprocessor_seconds: 0.001446247
  evaluation_seconds: 16.077914008000022
  line_search_seconds: 0
  minimizer_other_seconds: 27.203843638999977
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
