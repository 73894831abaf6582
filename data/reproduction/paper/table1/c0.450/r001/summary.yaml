seed: 13647608954419411079
experiment_seed: 2002
gelnet_commit: dc7ccd1db6f566932d2e8002a43164127fa49250
vacancy_concentration: 0.45
realization: 1
lx: 1024
ly: 768
vacancies: 353894
discarded_nodes: 21204
nodes: 411334
free_nodes: 410785
springs: 691710
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28706
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 197201.06353900576
energy: 9056.259227131874
energy_per_spring: 0.013092566577224376
max_force: 0.037382162590048146
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.738e-02."
wall_seconds: 463.184004021
timing:
  network_build_seconds: 0.355122794
  preprocessor_seconds: 0.457777502
  evaluation_seconds: 108.17122763199973
  line_search_seconds: 0
  minimizer_other_seconds: 354.51614874400025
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
checksum: fnv1a64:511908c48b2bdc2c
