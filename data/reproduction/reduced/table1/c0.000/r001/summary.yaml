seed: 3522253452807945413
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0
realization: 1
lx: 256
ly: 192
vacancies: 0
discarded_nodes: 0
nodes: 49152
free_nodes: 48896
springs: 146944
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28828
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 42248.905221198904
energy: 5985.772085269622
energy_per_spring: 0.0407350561116454
max_force: 0.22357838229127402
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.236e-01."
wall_seconds: 49.723257715
timing:
  network_build_seconds: 0.003832578
  preprocessor_seconds: 0.006471073
  evaluation_seconds: 16.80519574400014
  line_search_seconds: 0
  minimizer_other_seconds: 32.90941099699985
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
