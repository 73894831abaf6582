seed: 18334526763181795752
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.1
realization: 3
lx: 1024
ly: 768
vacancies: 78643
discarded_nodes: 0
nodes: 707789
free_nodes: 706875
springs: 1909425
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 29005
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 544180.3441170144
energy: 63711.741347139534
energy_per_spring: 0.03336697767502758
max_force: 0.8086497448341621
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 8.086e-01."
wall_seconds: 512.805675593
timing:
  network_build_seconds: 0.179626504
  preprocessor_seconds: 0.162924526
  evaluation_seconds: 193.3869484339997
  line_search_seconds: 0
  minimizer_other_seconds: 319.05946617700033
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
checksum: fnv1a64:d6c002d25ee328c6
