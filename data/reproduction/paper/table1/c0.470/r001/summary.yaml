seed: 15255360821612427237
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.47
realization: 1
lx: 1024
ly: 768
vacancies: 369623
discarded_nodes: 37791
nodes: 379018
free_nodes: 378492
springs: 621075
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28076
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 177013.8474222673
energy: 7772.772193907202
energy_per_spring: 0.012515029898011032
max_force: 0.40574189084907436
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.057e-01."
wall_seconds: 310.718292796
timing:
  network_build_seconds: 0.229971953
  preprocessor_seconds: 0.203877542
  evaluation_seconds: 97.56355299200018
  line_search_seconds: 0
  minimizer_other_seconds: 212.8982806279998
  postprocessor_seconds: 0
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
  refreshes:
    []
checkpoints:
  resumed: false
  resumed_at_iteration: 0
  written: 1
checksum: fnv1a64:49839474ee8fe3af
