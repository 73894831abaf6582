seed: 10643597250102647326
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.495
realization: 8
lx: 256
ly: 192
vacancies: 24330
discarded_nodes: 4695
nodes: 20127
free_nodes: 19994
springs: 31601
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28309
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 8982.861261876837
energy: 400.91185649290884
energy_per_spring: 0.012686682588934173
max_force: 2.0360215863969577e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.036e-05."
wall_seconds: 15.965087423
timing:
  network_build_seconds: 0.004293296
  preprocessor_seconds: 0.001054979
  evaluation_seconds: 4.729270359000039
  line_search_seconds: 0
  minimizer_other_seconds: 11.234288700999961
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
