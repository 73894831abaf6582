seed: 4659680100925843673
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.2
realization: 5
lx: 256
ly: 192
vacancies: 9830
discarded_nodes: 6
nodes: 39316
free_nodes: 39112
springs: 94062
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28119
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 26799.227240685617
energy: 2332.522015502449
energy_per_spring: 0.02479770805960376
max_force: 0.1421020264746596
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.421e-01."
wall_seconds: 39.642249403
timing:
  network_build_seconds: 0.005588187
  preprocessor_seconds: 0.002208595
  evaluation_seconds: 12.586608223000031
  line_search_seconds: 0
  minimizer_other_seconds: 27.05164777999997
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
