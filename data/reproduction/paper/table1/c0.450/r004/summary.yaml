seed: 10152460147719812835
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.45
realization: 4
lx: 1024
ly: 768
vacancies: 353894
discarded_nodes: 21075
nodes: 411463
free_nodes: 410895
springs: 692940
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28544
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 200317.14432268802
energy: 9051.911801830482
energy_per_spring: 0.013063052792204927
max_force: 0.48894684125942955
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.889e-01."
wall_seconds: 224.297281261
timing:
  network_build_seconds: 0.159285281
  preprocessor_seconds: 0.22565211
  evaluation_seconds: 65.45899505199958
  line_search_seconds: 0
  minimizer_other_seconds: 158.57779025500042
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
  written: 0
checksum: fnv1a64:ba2009f12089a66c
