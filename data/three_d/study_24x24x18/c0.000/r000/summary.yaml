seed: 9052444571130047020
experiment_seed: 2030
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
vacancy_concentration: 0
realization: 0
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
iterations: 2152
restarts: 1
evaluations: 2177
gradient_evaluations: 2177
initial_energy: 11527.688205288534
energy: 3117.1763116418774
energy_per_spring: 0.05154061361841729
max_force: 9.594403385035366e-07
force_tolerance: 1.0e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY. (after 1 restarts)"
wall_seconds: 38.059119356
timing:
  network_build_seconds: 0.007309857
  preprocessor_seconds: 0.010286092758178711
  evaluation_seconds: 28.816492795944214
  line_search_seconds: 0.02727508544921875
  minimizer_other_seconds: 11.10623812675476
  postprocessor_seconds: 0.0015461444854736328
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
checksum: fnv1a64:74cfaf715c1cc4d6
