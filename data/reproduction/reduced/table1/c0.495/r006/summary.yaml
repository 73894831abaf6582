seed: 7792990410132761237
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.495
realization: 6
lx: 256
ly: 192
vacancies: 24330
discarded_nodes: 7539
nodes: 17283
free_nodes: 17139
springs: 27525
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28080
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 7993.293426111384
energy: 348.3180584522148
energy_per_spring: 0.012654607028236687
max_force: 0.0001923064071786551
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.923e-04."
wall_seconds: 14.388504017
timing:
  network_build_seconds: 0.004254332
  preprocessor_seconds: 0.000559796
  evaluation_seconds: 4.282306411000016
  line_search_seconds: 0
  minimizer_other_seconds: 10.105089145999983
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
