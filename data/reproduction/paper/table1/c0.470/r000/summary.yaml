seed: 16154984605456548976
experiment_seed: 2002
gelnet_commit: dc7ccd1db6f566932d2e8002a43164127fa49250
vacancy_concentration: 0.47
realization: 0
lx: 1024
ly: 768
vacancies: 369623
discarded_nodes: 36233
nodes: 380576
free_nodes: 380035
springs: 622252
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27914
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 177220.16591817685
energy: 7795.622858475168
energy_per_spring: 0.012528080035861946
max_force: 0.013838129947212284
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.384e-02."
wall_seconds: 594.620354859
timing:
  network_build_seconds: 0.317954337
  preprocessor_seconds: 0.572110781
  evaluation_seconds: 156.05226919499844
  line_search_seconds: 0
  minimizer_other_seconds: 437.95648879500163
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
checksum: fnv1a64:fec27b7a981d021b
