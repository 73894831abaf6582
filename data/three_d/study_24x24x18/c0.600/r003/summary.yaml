seed: 8324137708207527981
experiment_seed: 2030
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
vacancy_concentration: 0.6
realization: 3
lx: 24
ly: 24
dimension: 3
lz: 18
vacancies: 6221
discarded_nodes: 23
nodes: 4124
free_nodes: 3886
springs: 9703
minimizer: lbfgs
threads: 1
lbfgs_rank: 20
iterations: 35248
restarts: 0
evaluations: 35287
gradient_evaluations: 35287
initial_energy: 1831.8040361940618
energy: 130.0046812015657
energy_per_spring: 0.013398400618526814
max_force: 7.574662219761592e-07
force_tolerance: 1.0e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY."
wall_seconds: 48.534607993
timing:
  network_build_seconds: 0.002570709
  preprocessor_seconds: 0.0005319118499755859
  evaluation_seconds: 31.976972579956055
  line_search_seconds: 0.0016143321990966797
  minimizer_other_seconds: 17.54656219482422
  postprocessor_seconds: 0.00034499168395996094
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
checksum: fnv1a64:f86f8015be678d8e
