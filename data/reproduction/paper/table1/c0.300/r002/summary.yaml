seed: 8031668958793183518
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.3
realization: 2
lx: 1024
ly: 768
vacancies: 235930
discarded_nodes: 767
nodes: 549735
free_nodes: 549018
springs: 1154522
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28389
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 329591.543315207
energy: 21821.26866118233
energy_per_spring: 0.018900695405702387
max_force: 0.7012461808169269
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 7.012e-01."
wall_seconds: 1052.956834074
timing:
  network_build_seconds: 0.427177597
  preprocessor_seconds: 0.58301137
  evaluation_seconds: 340.7363582369997
  line_search_seconds: 0
  minimizer_other_seconds: 711.4900217780003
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
  written: 3
checksum: fnv1a64:0d35b57b7db4312b
