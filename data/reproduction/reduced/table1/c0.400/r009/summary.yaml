seed: 11494404661681260942
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.4
realization: 9
lx: 256
ly: 192
vacancies: 19661
discarded_nodes: 441
nodes: 29050
free_nodes: 28895
springs: 52407
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28438
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 14950.527116238682
energy: 752.959714704124
energy_per_spring: 0.014367540876297519
max_force: 0.0091442526220685
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 9.144e-03."
wall_seconds: 26.303133223
timing:
  network_build_seconds: 0.004461203
  preprocessor_seconds: 0.001118629
  evaluation_seconds: 7.535194815000029
  line_search_seconds: 0
  minimizer_other_seconds: 18.764945302999973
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
