seed: 11256740176067301700
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.49
realization: 2
lx: 1024
ly: 768
vacancies: 385352
discarded_nodes: 72036
nodes: 329044
free_nodes: 328511
springs: 524698
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28412
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 149890.8884440245
energy: 6305.006889558782
energy_per_spring: 0.01201644925187209
max_force: 0.039447675879808575
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.945e-02."
wall_seconds: 296.803972037
timing:
  network_build_seconds: 0.129308156
  preprocessor_seconds: 0.040606961
  evaluation_seconds: 85.78594547899948
  line_search_seconds: 0
  minimizer_other_seconds: 210.9214249970005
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
checksum: fnv1a64:b0147cb2f9166688
