seed: 16213897030497564691
experiment_seed: 2004
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0
realization: 0
lx: 256
ly: 768
vacancies: 0
discarded_nodes: 0
nodes: 196608
free_nodes: 196352
springs: 589312
minimizer: paper_lbfgs
threads: 1
lbfgs_rank: 20
iterations: 29015
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 168104.40844837914
energy: 24640.234234548283
energy_per_spring: 0.04181186575964563
max_force: 0.38989916378343226
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.899e-01."
wall_seconds: 315.088900734
timing:
  network_build_seconds: 0.07767369
  preprocessor_seconds: 0.222728051
  evaluation_seconds: 106.98391705899954
  line_search_seconds: 0
  minimizer_other_seconds: 207.85872279700047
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
