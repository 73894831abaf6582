seed: 9122158650438653794
experiment_seed: 2002
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 0
lx: 1024
ly: 768
vacancies: 0
discarded_nodes: 0
nodes: 786432
free_nodes: 785408
springs: 2357248
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 29082
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 671494.2481276977
energy: 98588.78784581074
energy_per_spring: 0.041823680769189645
max_force: 4.16841943180075
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.168e+00."
wall_seconds: 1120.204354541
timing:
  network_build_seconds: 0.341942325
  preprocessor_seconds: 0.683292254
  evaluation_seconds: 272.6032273469984
  line_search_seconds: 0
  minimizer_other_seconds: 846.7612861940015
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
