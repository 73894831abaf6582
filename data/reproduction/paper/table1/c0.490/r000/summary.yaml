seed: 2450857875443200688
experiment_seed: 2002
gelnet_commit: dc7ccd1db6f566932d2e8002a43164127fa49250
vacancy_concentration: 0.49
realization: 0
lx: 1024
ly: 768
vacancies: 385352
discarded_nodes: 76667
nodes: 324413
free_nodes: 323902
springs: 517802
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28942
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 147775.14133132613
energy: 6284.300172364673
energy_per_spring: 0.01213649266006055
max_force: 0.006666952152465136
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 6.667e-03."
wall_seconds: 319.978713939
timing:
  network_build_seconds: 0.19226254
  preprocessor_seconds: 0.281032827
  evaluation_seconds: 73.95825395999975
  line_search_seconds: 0
  minimizer_other_seconds: 245.68462750700024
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
  flow_steps: 0
  flow_rejected_steps: 0
  flow_time: 0
  refreshes:
    []
checkpoints:
  resumed: false
  resumed_at_iteration: 0
  written: 1
checksum: fnv1a64:ba88db092b62c54c
