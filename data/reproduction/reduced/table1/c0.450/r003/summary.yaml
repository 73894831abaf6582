seed: 4577112658495650411
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.45
realization: 3
lx: 256
ly: 192
vacancies: 22118
discarded_nodes: 1432
nodes: 25602
free_nodes: 25463
springs: 42881
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27706
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 12630.702957641333
energy: 586.8595474230591
energy_per_spring: 0.01368577102733283
max_force: 0.0019665703762167253
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.967e-03."
wall_seconds: 24.328565162
timing:
  network_build_seconds: 0.004498643
  preprocessor_seconds: 0.001148425
  evaluation_seconds: 5.933082429000021
  line_search_seconds: 0
  minimizer_other_seconds: 18.39313969399998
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
