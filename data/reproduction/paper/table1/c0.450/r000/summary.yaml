seed: 16720021455327928958
experiment_seed: 2002
gelnet_commit: dc7ccd1db6f566932d2e8002a43164127fa49250
vacancy_concentration: 0.45
realization: 0
lx: 1024
ly: 768
vacancies: 353894
discarded_nodes: 21583
nodes: 410955
free_nodes: 410416
springs: 692047
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28358
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 199085.88600988718
energy: 9034.13716843284
energy_per_spring: 0.013054224884195496
max_force: 0.15062962251463663
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.506e-01."
wall_seconds: 867.609427624
timing:
  network_build_seconds: 0.341150797
  preprocessor_seconds: 0.324126127
  evaluation_seconds: 402.75020032599963
  line_search_seconds: 0
  minimizer_other_seconds: 464.4459367480004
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
checksum: fnv1a64:8cdb6149e1b11b8e
