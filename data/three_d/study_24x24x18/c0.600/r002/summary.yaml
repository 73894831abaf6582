seed: 16823298379664269192
experiment_seed: 2030
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
vacancy_concentration: 0.6
realization: 2
lx: 24
ly: 24
dimension: 3
lz: 18
vacancies: 6221
discarded_nodes: 17
nodes: 4130
free_nodes: 3895
springs: 9692
minimizer: lbfgs
threads: 1
lbfgs_rank: 20
iterations: 72146
restarts: 1
evaluations: 72879
gradient_evaluations: 72879
initial_energy: 1854.2121463149049
energy: 115.62574083319751
energy_per_spring: 0.011930018657985712
max_force: 8.636566635952803e-07
force_tolerance: 1.0e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY. (after 1 restarts)"
wall_seconds: 140.293228105
timing:
  network_build_seconds: 0.006610552
  preprocessor_seconds: 0.0011386871337890625
  evaluation_seconds: 90.46061325073242
  line_search_seconds: 0.04160761833190918
  minimizer_other_seconds: 51.776987075805664
  postprocessor_seconds: 0.004776954650878906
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
checksum: fnv1a64:7847669884c7d640
