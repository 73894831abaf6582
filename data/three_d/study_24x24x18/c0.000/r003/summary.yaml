seed: 13682218509533045951
experiment_seed: 2030
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
vacancy_concentration: 0
realization: 3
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
iterations: 1726
restarts: 1
evaluations: 1756
gradient_evaluations: 1756
initial_energy: 11540.286177717617
energy: 3176.717562993205
energy_per_spring: 0.052525091980707754
max_force: 8.091188949954642e-07
force_tolerance: 1.0e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY. (after 1 restarts)"
wall_seconds: 8.541568
timing:
  network_build_seconds: 0.002760259
  preprocessor_seconds: 0.004214048385620117
  evaluation_seconds: 6.792462348937988
  line_search_seconds: 0.0016617774963378906
  minimizer_other_seconds: 3.7174148559570312
  postprocessor_seconds: 0.009723901748657227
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
checksum: fnv1a64:12e477109d81e00d
