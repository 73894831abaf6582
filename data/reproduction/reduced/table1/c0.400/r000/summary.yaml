seed: 15909835046875776904
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.4
realization: 0
lx: 256
ly: 192
vacancies: 19661
discarded_nodes: 437
nodes: 29054
free_nodes: 28910
springs: 52442
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27668
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 14744.805504397742
energy: 762.0589929055383
energy_per_spring: 0.014531463195635908
max_force: 0.014427940582671623
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.443e-02."
wall_seconds: 23.278653789
timing:
  network_build_seconds: 0.004256367
  preprocessor_seconds: 0.003326272
  evaluation_seconds: 7.447783460000059
  line_search_seconds: 0
  minimizer_other_seconds: 15.82650197099994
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
