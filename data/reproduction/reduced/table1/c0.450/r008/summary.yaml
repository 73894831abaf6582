seed: 14257878045214762481
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.45
realization: 8
lx: 256
ly: 192
vacancies: 22118
discarded_nodes: 1634
nodes: 25400
free_nodes: 25264
springs: 42794
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28445
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 12421.366153943049
energy: 570.6601027135935
energy_per_spring: 0.013335049369388079
max_force: 0.004634822212908275
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.635e-03."
wall_seconds: 20.67479231
timing:
  network_build_seconds: 0.004751931
  preprocessor_seconds: 0.000850002
  evaluation_seconds: 5.454354838999979
  line_search_seconds: 0
  minimizer_other_seconds: 15.21874328600002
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
