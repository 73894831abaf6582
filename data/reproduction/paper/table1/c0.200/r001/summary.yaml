seed: 5892747959216684357
experiment_seed: 2002
gelnet_commit: dc7ccd1db6f566932d2e8002a43164127fa49250
vacancy_concentration: 0.2
realization: 1
lx: 1024
ly: 768
vacancies: 157286
discarded_nodes: 57
nodes: 629089
free_nodes: 628278
springs: 1508648
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28860
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 430458.17443003785
energy: 38334.14549979215
energy_per_spring: 0.02540960217346402
max_force: 0.2842260710923467
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.842e-01."
wall_seconds: 1034.183272214
timing:
  network_build_seconds: 0.258759645
  preprocessor_seconds: 0.473273435
  evaluation_seconds: 303.85092425300206
  line_search_seconds: 0
  minimizer_other_seconds: 729.747833602998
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
checksum: fnv1a64:7e9d534688bdc7f7
