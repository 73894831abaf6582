seed: 6457869715222204214
experiment_seed: 2030
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
vacancy_concentration: 0.4
realization: 1
lx: 24
ly: 24
dimension: 3
lz: 18
vacancies: 4147
discarded_nodes: 0
nodes: 6221
free_nodes: 5851
springs: 21796
minimizer: lbfgs
threads: 1
lbfgs_rank: 20
iterations: 2969
restarts: 1
evaluations: 2984
gradient_evaluations: 2984
initial_energy: 4129.909634029436
energy: 525.1979129794798
energy_per_spring: 0.024096068681385568
max_force: 8.876314059186319e-07
force_tolerance: 1.0e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY. (after 1 restarts)"
wall_seconds: 11.533547595
timing:
  network_build_seconds: 0.002861961
  preprocessor_seconds: 0.0021080970764160156
  evaluation_seconds: 8.655632734298706
  line_search_seconds: 0.00043010711669921875
  minimizer_other_seconds: 4.856039047241211
  postprocessor_seconds: 0.0003800392150878906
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
checksum: fnv1a64:459ac7df680d2bd3
