seed: 7137975664835915446
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.2
realization: 2
lx: 1024
ly: 768
vacancies: 157286
discarded_nodes: 61
nodes: 629085
free_nodes: 628268
springs: 1508638
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28669
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 429177.3200306164
energy: 38193.428760799754
energy_per_spring: 0.02531649657558656
max_force: 0.47077136807079967
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.708e-01."
wall_seconds: 1002.9701531190001
timing:
  network_build_seconds: 0.195832603
  preprocessor_seconds: 0.233276191
  evaluation_seconds: 142.22045428000058
  line_search_seconds: 0
  minimizer_other_seconds: 257.60641537799944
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
  resumed: true
  resumed_at_iteration: 13211
  written: 1
checksum: fnv1a64:93924234a0f77a61
