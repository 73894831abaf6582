seed: 3904252353003767707
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.2
realization: 8
lx: 256
ly: 192
vacancies: 9830
discarded_nodes: 5
nodes: 39317
free_nodes: 39112
springs: 94098
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28584
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 27333.983243569866
energy: 2422.82656924826
energy_per_spring: 0.025747907173885313
max_force: 0.10057401129915564
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.006e-01."
wall_seconds: 38.946486965
timing:
  network_build_seconds: 0.004977366
  preprocessor_seconds: 0.001729892
  evaluation_seconds: 14.099082368000074
  line_search_seconds: 0
  minimizer_other_seconds: 24.843966572999925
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
