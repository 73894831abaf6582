seed: 6938983573358319672
experiment_seed: 2030
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
vacancy_concentration: 0.2
realization: 3
lx: 24
ly: 24
dimension: 3
lz: 18
vacancies: 2074
discarded_nodes: 0
nodes: 8294
free_nodes: 7847
springs: 38692
minimizer: lbfgs
threads: 1
lbfgs_rank: 20
iterations: 2696
restarts: 1
evaluations: 2747
gradient_evaluations: 2747
initial_energy: 7378.961921391218
energy: 1428.1171565265383
energy_per_spring: 0.036909882056408
max_force: 8.892443348340606e-07
force_tolerance: 1.0e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY. (after 1 restarts)"
wall_seconds: 32.06715384
timing:
  network_build_seconds: 0.002769596
  preprocessor_seconds: 0.0072591304779052734
  evaluation_seconds: 23.442885398864746
  line_search_seconds: 0.02374100685119629
  minimizer_other_seconds: 10.509061574935913
  postprocessor_seconds: 0.00522923469543457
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
checksum: fnv1a64:26fc18f4a1f0b5f1
