seed: 8405065564715707811
experiment_seed: 2002
gelnet_commit: dc7ccd1db6f566932d2e8002a43164127fa49250
vacancy_concentration: 0.4
realization: 1
lx: 1024
ly: 768
vacancies: 314573
discarded_nodes: 6835
nodes: 465024
free_nodes: 464397
springs: 843866
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28175
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 240585.0181468286
energy: 12110.031520664288
energy_per_spring: 0.014350657000832228
max_force: 0.16213062762956826
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.621e-01."
wall_seconds: 554.664327719
timing:
  network_build_seconds: 0.280509416
  preprocessor_seconds: 0.479267169
  evaluation_seconds: 137.03304058499887
  line_search_seconds: 0
  minimizer_other_seconds: 417.0590792600011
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
checksum: fnv1a64:26158c6e6af9e0f1
