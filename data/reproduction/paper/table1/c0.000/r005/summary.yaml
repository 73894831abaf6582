seed: 2127501504209119151
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0
realization: 5
lx: 1024
ly: 768
vacancies: 0
discarded_nodes: 0
nodes: 786432
free_nodes: 785408
springs: 2357248
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28224
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 673421.5424518072
energy: 98659.33943152156
energy_per_spring: 0.041853610409902375
max_force: 0.47420490772723145
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.742e-01."
wall_seconds: 1199.931650615
timing:
  network_build_seconds: 0.221614983
  preprocessor_seconds: 0.594550138
  evaluation_seconds: 501.00830755799814
  line_search_seconds: 0
  minimizer_other_seconds: 698.201724987002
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
  written: 3
checksum: fnv1a64:dd3005c0e6d32ce6
