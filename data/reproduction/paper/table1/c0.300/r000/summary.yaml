seed: 10715350017276381787
experiment_seed: 2002
gelnet_commit: dc7ccd1db6f566932d2e8002a43164127fa49250
vacancy_concentration: 0.3
realization: 0
lx: 1024
ly: 768
vacancies: 235930
discarded_nodes: 767
nodes: 549735
free_nodes: 549007
springs: 1154718
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28141
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 331412.02825537074
energy: 21840.470157122778
energy_per_spring: 0.0189141159634844
max_force: 0.1594039878816217
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.594e-01."
wall_seconds: 798.720715983
timing:
  network_build_seconds: 0.209696265
  preprocessor_seconds: 0.594389533
  evaluation_seconds: 182.7268272930003
  line_search_seconds: 0
  minimizer_other_seconds: 615.2964573359998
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
checksum: fnv1a64:efe6321944c668ff
