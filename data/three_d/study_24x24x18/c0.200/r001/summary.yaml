seed: 9626557824931490382
experiment_seed: 2030
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
vacancy_concentration: 0.2
realization: 1
lx: 24
ly: 24
dimension: 3
lz: 18
vacancies: 2074
discarded_nodes: 0
nodes: 8294
free_nodes: 7834
springs: 38715
minimizer: lbfgs
threads: 1
lbfgs_rank: 20
iterations: 2854
restarts: 1
evaluations: 2886
gradient_evaluations: 2886
initial_energy: 7439.953360490767
energy: 1477.1050864103702
energy_per_spring: 0.03815330198657808
max_force: 8.792626857156982e-07
force_tolerance: 1.0e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY. (after 1 restarts)"
wall_seconds: 26.507773356
timing:
  network_build_seconds: 0.003818052
  preprocessor_seconds: 0.0061032772064208984
  evaluation_seconds: 20.170060634613037
  line_search_seconds: 0.015949010848999023
  minimizer_other_seconds: 8.286317110061646
  postprocessor_seconds: 0.005722999572753906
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
checksum: fnv1a64:e917d32dec720429
