seed: 8833769578218082471
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.2
realization: 3
lx: 1024
ly: 768
vacancies: 157286
discarded_nodes: 57
nodes: 629089
free_nodes: 628273
springs: 1508492
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28777
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 430731.18304757186
energy: 38410.32775394716
energy_per_spring: 0.025462732154991317
max_force: 0.890945923411587
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 8.909e-01."
wall_seconds: 535.192446774
timing:
  network_build_seconds: 0.170563416
  preprocessor_seconds: 0.269610108
  evaluation_seconds: 187.2221445780011
  line_search_seconds: 0
  minimizer_other_seconds: 347.6292335349989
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
checksum: fnv1a64:be1a89fe85786b04
