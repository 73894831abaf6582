seed: 12594850323345164969
experiment_seed: 2030
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
vacancy_concentration: 0.4
realization: 2
lx: 24
ly: 24
dimension: 3
lz: 18
vacancies: 4147
discarded_nodes: 0
nodes: 6221
free_nodes: 5872
springs: 21772
minimizer: lbfgs
threads: 1
lbfgs_rank: 20
iterations: 5181
restarts: 1
evaluations: 5233
gradient_evaluations: 5233
initial_energy: 4170.768655647508
energy: 515.4749721312534
energy_per_spring: 0.023676050529636845
max_force: 6.195503112760292e-07
force_tolerance: 1.0e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY. (after 1 restarts)"
wall_seconds: 37.78330312
timing:
  network_build_seconds: 0.005218476
  preprocessor_seconds: 0.0020592212677001953
  evaluation_seconds: 26.059999704360962
  line_search_seconds: 0.0024073123931884766
  minimizer_other_seconds: 13.697471857070923
  postprocessor_seconds: 0.0006198883056640625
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
checksum: fnv1a64:7d13978d8ba9c5cf
