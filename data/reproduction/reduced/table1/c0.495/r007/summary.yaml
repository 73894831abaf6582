seed: 751613286334902074
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.495
realization: 7
lx: 256
ly: 192
vacancies: 24330
discarded_nodes: 10308
nodes: 14514
free_nodes: 14381
springs: 22831
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27967
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 6629.979371772809
energy: 284.88685309937745
energy_per_spring: 0.012478071617510291
max_force: 7.049857973677118e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 7.050e-05."
wall_seconds: 11.766296492
timing:
  network_build_seconds: 0.004264792
  preprocessor_seconds: 0.00048796
  evaluation_seconds: 3.5651445450000128
  line_search_seconds: 0
  minimizer_other_seconds: 8.200143105999986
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
