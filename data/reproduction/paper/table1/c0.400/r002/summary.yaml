seed: 9839527307145782252
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.4
realization: 2
lx: 1024
ly: 768
vacancies: 314573
discarded_nodes: 7065
nodes: 464794
free_nodes: 464182
springs: 843046
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28366
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 240494.9617098098
energy: 12120.450216160047
energy_per_spring: 0.01437697375488413
max_force: 0.3581400098148131
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.581e-01."
wall_seconds: 669.494098922
timing:
  network_build_seconds: 0.350917237
  preprocessor_seconds: 0.372899247
  evaluation_seconds: 203.37660444800096
  line_search_seconds: 0
  minimizer_other_seconds: 465.66801911899904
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
checksum: fnv1a64:e635eb1685271d10
