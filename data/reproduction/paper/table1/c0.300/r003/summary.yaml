seed: 2312074437344930941
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.3
realization: 3
lx: 1024
ly: 768
vacancies: 235930
discarded_nodes: 724
nodes: 549778
free_nodes: 549061
springs: 1154243
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28988
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 328172.2350129719
energy: 21556.320752910466
energy_per_spring: 0.01867572144939191
max_force: 0.2864899028827782
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.865e-01."
wall_seconds: 492.15857703
timing:
  network_build_seconds: 0.225737502
  preprocessor_seconds: 0.42280827
  evaluation_seconds: 152.7489500959984
  line_search_seconds: 0
  minimizer_other_seconds: 338.8910584860016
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
checksum: fnv1a64:75568bbd1db768a2
