seed: 10672253052804001446
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.47
realization: 3
lx: 1024
ly: 768
vacancies: 369623
discarded_nodes: 37045
nodes: 379764
free_nodes: 379246
springs: 621982
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28888
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 176636.67598223058
energy: 7865.476507337497
energy_per_spring: 0.012645826579125276
max_force: 0.009095822856583113
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 9.096e-03."
wall_seconds: 326.122391059
timing:
  network_build_seconds: 0.146918165
  preprocessor_seconds: 0.19006631
  evaluation_seconds: 100.30199355999967
  line_search_seconds: 0
  minimizer_other_seconds: 225.57688273200029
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
checksum: fnv1a64:f48e5b871ebd071e
