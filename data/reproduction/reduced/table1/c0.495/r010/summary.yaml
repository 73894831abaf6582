seed: 1317241020838052604
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.495
realization: 10
lx: 256
ly: 192
vacancies: 24330
discarded_nodes: 4347
nodes: 20475
free_nodes: 20329
springs: 32343
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28321
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 9293.152944834628
energy: 413.1015612370999
energy_per_spring: 0.01277251835751476
max_force: 0.0021116738161843784
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.112e-03."
wall_seconds: 17.010076194
timing:
  network_build_seconds: 0.004158611
  preprocessor_seconds: 0.000868848
  evaluation_seconds: 5.203530018999995
  line_search_seconds: 0
  minimizer_other_seconds: 11.804857399000007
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
