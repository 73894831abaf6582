seed: 11314489130817381638
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.495
realization: 1
lx: 1024
ly: 768
vacancies: 389284
discarded_nodes: 118228
nodes: 278920
free_nodes: 278383
springs: 442627
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28785
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 126036.78148501422
energy: 5377.093331582747
energy_per_spring: 0.012148136764324696
max_force: 0.00482147722528886
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.821e-03."
wall_seconds: 351.178286833
timing:
  network_build_seconds: 0.143846025
  preprocessor_seconds: 0.176102238
  evaluation_seconds: 104.81406450200092
  line_search_seconds: 0
  minimizer_other_seconds: 246.1501026779991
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
checksum: fnv1a64:b300db473030cefb
