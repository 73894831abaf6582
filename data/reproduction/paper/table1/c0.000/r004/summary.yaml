seed: 11441007347287525443
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0
realization: 4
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
iterations: 29079
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 673816.7366752656
energy: 98822.73310876336
energy_per_spring: 0.0419229258477527
max_force: 1.8971781931306233
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.897e+00."
wall_seconds: 541.637041047
timing:
  network_build_seconds: 0.29915768
  preprocessor_seconds: 0.549050729
  evaluation_seconds: 231.28539928100028
  line_search_seconds: 0
  minimizer_other_seconds: 309.71510839999974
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
checksum: fnv1a64:e8146c5200515433
