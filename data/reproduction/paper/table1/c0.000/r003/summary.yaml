seed: 12675785859137556384
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0
realization: 3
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
iterations: 29146
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 670771.7714732449
energy: 98527.41316771111
energy_per_spring: 0.04179764418835486
max_force: 0.7657575584659195
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 7.658e-01."
wall_seconds: 1033.47565268
timing:
  network_build_seconds: 0.428685533
  preprocessor_seconds: 0.917012574
  evaluation_seconds: 423.90717312900193
  line_search_seconds: 0
  minimizer_other_seconds: 608.5396405159981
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
checksum: fnv1a64:48d390d29053449f
