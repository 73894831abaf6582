seed: 139276047169627188
experiment_seed: 2030
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
vacancy_concentration: 0.2
realization: 0
lx: 24
ly: 24
dimension: 3
lz: 18
vacancies: 2074
discarded_nodes: 0
nodes: 8294
free_nodes: 7840
springs: 38776
minimizer: lbfgs
threads: 1
lbfgs_rank: 20
iterations: 2492
restarts: 1
evaluations: 2520
gradient_evaluations: 2520
initial_energy: 7465.671922421776
energy: 1476.3702901479107
energy_per_spring: 0.03807433180699171
max_force: 8.47693979288966e-07
force_tolerance: 1.0e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY. (after 1 restarts)"
wall_seconds: 10.662298459
timing:
  network_build_seconds: 0.002768795
  preprocessor_seconds: 0.0031158924102783203
  evaluation_seconds: 8.125462055206299
  line_search_seconds: 0.0015017986297607422
  minimizer_other_seconds: 4.52038311958313
  postprocessor_seconds: 0.0006861686706542969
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
checksum: fnv1a64:359807005b7dbab5
