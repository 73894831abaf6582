seed: 10033259005503424990
experiment_seed: 2030
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
vacancy_concentration: 0.6
realization: 0
lx: 24
ly: 24
dimension: 3
lz: 18
vacancies: 6221
discarded_nodes: 19
nodes: 4128
free_nodes: 3893
springs: 9620
minimizer: lbfgs
threads: 1
lbfgs_rank: 20
iterations: 31498
restarts: 0
evaluations: 31513
gradient_evaluations: 31513
initial_energy: 1856.8477701340248
energy: 119.53708229178676
energy_per_spring: 0.012425892130123364
max_force: 9.99036977450407e-07
force_tolerance: 1.0e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY."
wall_seconds: 92.515799144
timing:
  network_build_seconds: 0.002540452
  preprocessor_seconds: 0.0033600330352783203
  evaluation_seconds: 58.189948320388794
  line_search_seconds: 0.0008893013000488281
  minimizer_other_seconds: 35.31539535522461
  postprocessor_seconds: 0.0007710456848144531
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
  hessian_vector_products: 0
  rejected_steps: 0
  refreshes:
    []
checkpoints:
  resumed: false
  resumed_at_iteration: 0
  written: 1
checksum: fnv1a64:3c18463fec39550d
