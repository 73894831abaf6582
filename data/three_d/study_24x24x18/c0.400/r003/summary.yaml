seed: 1591256332280413518
experiment_seed: 2030
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
vacancy_concentration: 0.4
realization: 3
lx: 24
ly: 24
dimension: 3
lz: 18
vacancies: 4147
discarded_nodes: 0
nodes: 6221
free_nodes: 5854
springs: 21789
minimizer: lbfgs
threads: 1
lbfgs_rank: 20
iterations: 3738
restarts: 1
evaluations: 3795
gradient_evaluations: 3795
initial_energy: 4281.9354901349725
energy: 515.1934963458754
energy_per_spring: 0.023644659981911762
max_force: 6.600911618345751e-07
force_tolerance: 1.0e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY. (after 1 restarts)"
wall_seconds: 17.883952485
timing:
  network_build_seconds: 0.00280289
  preprocessor_seconds: 0.002380847930908203
  evaluation_seconds: 12.600106239318848
  line_search_seconds: 0.005873918533325195
  minimizer_other_seconds: 7.222615003585815
  postprocessor_seconds: 0.00037980079650878906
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
checksum: fnv1a64:f6727b60f4c1a5ee
