seed: 15277518081840732277
experiment_seed: 2030
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
vacancy_concentration: 0
realization: 1
lx: 24
ly: 24
dimension: 3
lz: 18
vacancies: 0
discarded_nodes: 0
nodes: 10368
free_nodes: 9792
springs: 60480
minimizer: lbfgs
threads: 1
lbfgs_rank: 20
iterations: 2347
restarts: 1
evaluations: 2373
gradient_evaluations: 2373
initial_energy: 11595.175043306335
energy: 3149.901060731565
energy_per_spring: 0.0520816974327309
max_force: 8.80660522055432e-07
force_tolerance: 1.0e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY. (after 1 restarts)"
wall_seconds: 15.482938549
timing:
  network_build_seconds: 0.002674005
  preprocessor_seconds: 0.009896039962768555
  evaluation_seconds: 12.268416166305542
  line_search_seconds: 0.0017101764678955078
  minimizer_other_seconds: 5.174647808074951
  postprocessor_seconds: 0.0010030269622802734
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
  written: 0
checksum: fnv1a64:9b2ce8edaca66d42
