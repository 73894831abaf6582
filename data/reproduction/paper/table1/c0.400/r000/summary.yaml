seed: 15909835046875776904
experiment_seed: 2002
gelnet_commit: 29e28191dbe47c29ec3c8edc04502d179e91a9f8
vacancy_concentration: 0.4
realization: 0
lx: 1024
ly: 768
vacancies: 314573
discarded_nodes: 6555
nodes: 465304
free_nodes: 464680
springs: 843817
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28849
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 239661.19568276888
energy: 12149.469790422963
energy_per_spring: 0.014398228277485478
max_force: 0.06988132189867637
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 6.988e-02."
wall_seconds: 546.709849265
timing:
  network_build_seconds: 0.100442277
  preprocessor_seconds: 0.081871434
  evaluation_seconds: 108.23336598900035
  line_search_seconds: 0
  minimizer_other_seconds: 438.3490456799996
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
  written: 1
checksum: fnv1a64:728963ff5ebf20ec
