seed: 13081308811688069822
experiment_seed: 2030
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
vacancy_concentration: 0.4
realization: 0
lx: 24
ly: 24
dimension: 3
lz: 18
vacancies: 4147
discarded_nodes: 0
nodes: 6221
free_nodes: 5895
springs: 21761
minimizer: lbfgs
threads: 1
lbfgs_rank: 20
iterations: 4467
restarts: 1
evaluations: 4495
gradient_evaluations: 4495
initial_energy: 4107.301580939909
energy: 460.08779110938474
energy_per_spring: 0.02114276876565345
max_force: 9.564571402786298e-07
force_tolerance: 1.0e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY. (after 1 restarts)"
wall_seconds: 23.098426338
timing:
  network_build_seconds: 0.00284514
  preprocessor_seconds: 0.005948066711425781
  evaluation_seconds: 17.0190269947052
  line_search_seconds: 0.005217313766479492
  minimizer_other_seconds: 8.054811716079712
  postprocessor_seconds: 0.0004029273986816406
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
checksum: fnv1a64:8b1dc495662224ac
