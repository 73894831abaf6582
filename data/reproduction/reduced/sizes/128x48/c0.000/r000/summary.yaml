seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 0
lx: 128
ly: 48
vacancies: 0
discarded_nodes: 0
nodes: 6144
free_nodes: 6016
springs: 18176
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 9823
restarts: 0
evaluations: 10206
gradient_evaluations: 10206
initial_energy: 5282.41392933301
energy: 753.1642041425558
energy_per_spring: 0.041437291161012094
max_force: 7.853249653771988e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 7.853e-07 < 1.0e-06."
wall_seconds: 2.320710357
timing:
  network_build_seconds: 0.002457033
  preprocessor_seconds: 0.00812419
  evaluation_seconds: 1.0879205039999982
  line_search_seconds: 0
  minimizer_other_seconds: 1.2241637570000017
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
