seed: 11150690427469972358
experiment_seed: 2030
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
vacancy_concentration: 0.2
realization: 2
lx: 24
ly: 24
dimension: 3
lz: 18
vacancies: 2074
discarded_nodes: 0
nodes: 8294
free_nodes: 7827
springs: 38709
minimizer: lbfgs
threads: 1
lbfgs_rank: 20
iterations: 3912
restarts: 1
evaluations: 3946
gradient_evaluations: 3946
initial_energy: 7448.402854006037
energy: 1469.8375283880266
energy_per_spring: 0.037971467317368744
max_force: 9.141305120363707e-07
force_tolerance: 1.0e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY. (after 1 restarts)"
wall_seconds: 33.424116896
timing:
  network_build_seconds: 0.002837194
  preprocessor_seconds: 0.007559776306152344
  evaluation_seconds: 24.615782022476196
  line_search_seconds: 0.0017979145050048828
  minimizer_other_seconds: 10.778398036956787
  postprocessor_seconds: 0.004937171936035156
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
checksum: fnv1a64:f0ae615f808b6e0d
