seed: 15913563236631206784
experiment_seed: 2002
gelnet_commit: 29e28191dbe47c29ec3c8edc04502d179e91a9f8
vacancy_concentration: 0.495
realization: 0
lx: 1024
ly: 768
vacancies: 389284
discarded_nodes: 124748
nodes: 272400
free_nodes: 271873
springs: 432659
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28632
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 123237.85840365676
energy: 5303.5473397968635
energy_per_spring: 0.012258030781277782
max_force: 0.002297655080014782
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.298e-03."
wall_seconds: 278.850900469
timing:
  network_build_seconds: 0.064813589
  preprocessor_seconds: 0.014230313
  evaluation_seconds: 54.26200168400016
  line_search_seconds: 0
  minimizer_other_seconds: 224.54978349599986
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
checkpoints:
  resumed: false
  resumed_at_iteration: 0
  written: 0
checksum: fnv1a64:39255023df11a52e
