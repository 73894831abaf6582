seed: 13601287285519389808
experiment_seed: 2002
gelnet_commit: 29e28191dbe47c29ec3c8edc04502d179e91a9f8
vacancy_concentration: 0.2
realization: 0
lx: 1024
ly: 768
vacancies: 157286
discarded_nodes: 47
nodes: 629099
free_nodes: 628280
springs: 1508725
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28586
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 431043.579033991
energy: 38587.86988561857
energy_per_spring: 0.025576476750646122
max_force: 0.445550470714405
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.456e-01."
wall_seconds: 777.13243251
timing:
  network_build_seconds: 0.187657956
  preprocessor_seconds: 0.572693395
  evaluation_seconds: 182.57430404900055
  line_search_seconds: 0
  minimizer_other_seconds: 593.8818118649995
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
  refreshes:
    []
checkpoints:
  resumed: false
  resumed_at_iteration: 0
  written: 2
checksum: fnv1a64:6a1ac3a60475f794
