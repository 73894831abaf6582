seed: 15255360821612427237
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.47
realization: 1
lx: 256
ly: 192
vacancies: 23101
discarded_nodes: 2624
nodes: 23427
free_nodes: 23282
springs: 38369
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28361
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 10957.875105829213
energy: 521.2903166503521
energy_per_spring: 0.013586236718453755
max_force: 0.0020357246750973834
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.036e-03."
wall_seconds: 17.632043576
timing:
  network_build_seconds: 0.004474047
  preprocessor_seconds: 0.000937207
  evaluation_seconds: 4.4126385110000195
  line_search_seconds: 0
  minimizer_other_seconds: 13.217769980999982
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
