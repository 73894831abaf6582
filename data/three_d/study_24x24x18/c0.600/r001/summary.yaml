seed: 1834960074245934746
experiment_seed: 2030
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
vacancy_concentration: 0.6
realization: 1
lx: 24
ly: 24
dimension: 3
lz: 18
vacancies: 6221
discarded_nodes: 7
nodes: 4140
free_nodes: 3894
springs: 9633
minimizer: lbfgs
threads: 1
lbfgs_rank: 20
iterations: 45395
restarts: 0
evaluations: 45585
gradient_evaluations: 45585
initial_energy: 1789.0145883047485
energy: 132.76339240242456
energy_per_spring: 0.013782143922186707
max_force: 9.504765363516077e-07
force_tolerance: 1.0e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY."
wall_seconds: 129.998740523
timing:
  network_build_seconds: 0.002640532
  preprocessor_seconds: 0.0006239414215087891
  evaluation_seconds: 82.7528326511383
  line_search_seconds: 0.01567363739013672
  minimizer_other_seconds: 48.22485375404358
  postprocessor_seconds: 0.001055002212524414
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
  written: 2
checksum: fnv1a64:0a36bfb526f60fd0
