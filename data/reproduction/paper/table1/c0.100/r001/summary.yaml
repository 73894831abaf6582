seed: 2763152294744512206
experiment_seed: 2002
gelnet_commit: dc7ccd1db6f566932d2e8002a43164127fa49250
vacancy_concentration: 0.1
realization: 1
lx: 1024
ly: 768
vacancies: 78643
discarded_nodes: 0
nodes: 707789
free_nodes: 706887
springs: 1909444
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28434
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 545144.5192872974
energy: 63618.24720964948
energy_per_spring: 0.03331768159194482
max_force: 2.936874850049583
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.937e+00."
wall_seconds: 1343.796694329
timing:
  network_build_seconds: 0.2891431
  preprocessor_seconds: 0.497059523
  evaluation_seconds: 751.0904341070037
  line_search_seconds: 0
  minimizer_other_seconds: 592.1047276879964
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
checksum: fnv1a64:82fcdc810f42d357
