seed: 17867069566241478893
experiment_seed: 2030
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
vacancy_concentration: 0
realization: 2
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
iterations: 1387
restarts: 1
evaluations: 1401
gradient_evaluations: 1401
initial_energy: 11489.758117924875
energy: 3126.7461658749694
energy_per_spring: 0.051698845335234285
max_force: 8.135384935367695e-07
force_tolerance: 1.0e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY. (after 1 restarts)"
wall_seconds: 7.215493196
timing:
  network_build_seconds: 0.002761611
  preprocessor_seconds: 0.0045621395111083984
  evaluation_seconds: 5.827303409576416
  line_search_seconds: 0.008982419967651367
  minimizer_other_seconds: 3.3551151752471924
  postprocessor_seconds: 0.003509044647216797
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
checksum: fnv1a64:ef93c84e761ddf8b
