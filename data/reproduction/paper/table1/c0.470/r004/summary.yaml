seed: 13172417138310119281
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.47
realization: 4
lx: 1024
ly: 768
vacancies: 369623
discarded_nodes: 36665
nodes: 380144
free_nodes: 379598
springs: 622778
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28225
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 177047.16341345353
energy: 7842.7402196881185
energy_per_spring: 0.012593155538069936
max_force: 0.05196852012318544
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 5.197e-02."
wall_seconds: 493.363162409
timing:
  network_build_seconds: 0.353379902
  preprocessor_seconds: 0.370730158
  evaluation_seconds: 149.16465982799943
  line_search_seconds: 0
  minimizer_other_seconds: 343.72375766800053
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
checksum: fnv1a64:a09a13e69b474dbb
