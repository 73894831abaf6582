seed: 14467289678881667381
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.4
realization: 3
lx: 1024
ly: 768
vacancies: 314573
discarded_nodes: 7324
nodes: 464535
free_nodes: 463922
springs: 842338
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28529
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 240244.3859845802
energy: 12144.555044002775
energy_per_spring: 0.014417674429982708
max_force: 0.13360995044270557
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.336e-01."
wall_seconds: 384.06475545
timing:
  network_build_seconds: 0.12689715
  preprocessor_seconds: 0.153489623
  evaluation_seconds: 116.73556625099963
  line_search_seconds: 0
  minimizer_other_seconds: 267.1364380440004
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
checksum: fnv1a64:cfa301e65373fb50
