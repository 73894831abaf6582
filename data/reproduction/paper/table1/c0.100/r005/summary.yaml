seed: 7969372111450965147
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.1
realization: 5
lx: 1024
ly: 768
vacancies: 78643
discarded_nodes: 1
nodes: 707788
free_nodes: 706863
springs: 1909504
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28911
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 543728.135022519
energy: 64033.636077518095
energy_per_spring: 0.033534172265424995
max_force: 0.4225896048090985
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.226e-01."
wall_seconds: 852.791831584
timing:
  network_build_seconds: 0.427534603
  preprocessor_seconds: 0.50396242
  evaluation_seconds: 309.97046119000095
  line_search_seconds: 0
  minimizer_other_seconds: 542.224778266999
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
  written: 2
checksum: fnv1a64:0274fe5b9a637602
