seed: 17498278056614468623
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.3
realization: 4
lx: 1024
ly: 768
vacancies: 235930
discarded_nodes: 750
nodes: 549752
free_nodes: 549025
springs: 1154928
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28700
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 330329.23688735283
energy: 21851.67910545283
energy_per_spring: 0.01892038214109696
max_force: 0.8978186284876513
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 8.978e-01."
wall_seconds: 278.722419491
timing:
  network_build_seconds: 0.143515329
  preprocessor_seconds: 0.152744862
  evaluation_seconds: 91.2324603639996
  line_search_seconds: 0
  minimizer_other_seconds: 187.29594388600037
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
checksum: fnv1a64:2d36c13f0bc19634
