seed: 5697702938063259759
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.2
realization: 4
lx: 256
ly: 192
vacancies: 9830
discarded_nodes: 1
nodes: 39321
free_nodes: 39115
springs: 94006
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 26717
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 28688.740268708385
energy: 2392.245067711473
energy_per_spring: 0.025447791286848424
max_force: 0.2527446011328993
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.527e-01."
wall_seconds: 39.654164552
timing:
  network_build_seconds: 0.004065606
  preprocessor_seconds: 0.001281016
  evaluation_seconds: 12.815982482999978
  line_search_seconds: 0
  minimizer_other_seconds: 26.83529297200002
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
