seed: 4322583793960813393
experiment_seed: 2002
gelnet_commit: dc7ccd1db6f566932d2e8002a43164127fa49250
vacancy_concentration: 0.3
realization: 1
lx: 1024
ly: 768
vacancies: 235930
discarded_nodes: 769
nodes: 549733
free_nodes: 549006
springs: 1155320
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28510
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 329263.97342131345
energy: 21684.51682907239
energy_per_spring: 0.018769273300100742
max_force: 0.2859978182933667
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.860e-01."
wall_seconds: 719.606626425
timing:
  network_build_seconds: 0.248199189
  preprocessor_seconds: 0.632367495
  evaluation_seconds: 201.8282798260004
  line_search_seconds: 0
  minimizer_other_seconds: 517.0436580189996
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
checksum: fnv1a64:c35cfa4423da2477
