seed: 10456010012594867749
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.495
realization: 2
lx: 1024
ly: 768
vacancies: 389284
discarded_nodes: 91541
nodes: 305607
free_nodes: 305079
springs: 484274
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28778
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 137234.58191743275
energy: 5861.5593792179325
energy_per_spring: 0.012103807718807808
max_force: 0.0018157383767251625
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.816e-03."
wall_seconds: 441.070213485
timing:
  network_build_seconds: 0.201156789
  preprocessor_seconds: 0.237120383
  evaluation_seconds: 132.26765397099982
  line_search_seconds: 0
  minimizer_other_seconds: 308.5032525900002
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
checksum: fnv1a64:44a6cb316cbbd608
