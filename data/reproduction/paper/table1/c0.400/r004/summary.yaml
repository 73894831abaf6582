seed: 17974612444015525975
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.4
realization: 4
lx: 1024
ly: 768
vacancies: 314573
discarded_nodes: 7026
nodes: 464833
free_nodes: 464227
springs: 843524
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28194
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 239936.07652006426
energy: 12111.549681074343
energy_per_spring: 0.01435827514222991
max_force: 1.0832561421785096
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.083e+00."
wall_seconds: 183.692110346
timing:
  network_build_seconds: 0.12492806
  preprocessor_seconds: 0.093815694
  evaluation_seconds: 55.41995782199969
  line_search_seconds: 0
  minimizer_other_seconds: 128.15019082400033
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
checksum: fnv1a64:07dab8f5620b962f
