seed: 6049947469057808472
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.49
realization: 1
lx: 1024
ly: 768
vacancies: 385352
discarded_nodes: 84562
nodes: 316518
free_nodes: 315989
springs: 504633
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28306
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 144451.53213957042
energy: 6166.740774438099
energy_per_spring: 0.012220248724197781
max_force: 0.018974237397661235
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.897e-02."
wall_seconds: 362.863055685
timing:
  network_build_seconds: 0.121312932
  preprocessor_seconds: 0.049093507
  evaluation_seconds: 110.85622794300032
  line_search_seconds: 0
  minimizer_other_seconds: 251.9225482119997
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
checksum: fnv1a64:2e57a8bec5cd09a2
