seed: 10379082033629304387
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.49
realization: 7
lx: 256
ly: 192
vacancies: 24084
discarded_nodes: 5537
nodes: 19531
free_nodes: 19401
springs: 31123
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28566
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 8712.07918067857
energy: 393.67299550499087
energy_per_spring: 0.012648941153005522
max_force: 0.00023242327917982752
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.324e-04."
wall_seconds: 15.960836376
timing:
  network_build_seconds: 0.004606206
  preprocessor_seconds: 0.000820487
  evaluation_seconds: 4.827644698000058
  line_search_seconds: 0
  minimizer_other_seconds: 11.13167958699994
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
