seed: 2722516887026992219
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.1
realization: 2
lx: 1024
ly: 768
vacancies: 78643
discarded_nodes: 1
nodes: 707788
free_nodes: 706873
springs: 1909441
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28931
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 546108.7864159807
energy: 64057.12454691644
energy_per_spring: 0.03354757991837215
max_force: 1.2556997252175175
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.256e+00."
wall_seconds: 1233.050624103
timing:
  network_build_seconds: 0.370081971
  preprocessor_seconds: 0.391363034
  evaluation_seconds: 452.63332622699625
  line_search_seconds: 0
  minimizer_other_seconds: 779.8185035390037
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
  written: 4
checksum: fnv1a64:4d43d394d08da2ad
