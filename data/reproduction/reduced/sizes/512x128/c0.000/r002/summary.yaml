seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 2
lx: 512
ly: 128
vacancies: 0
discarded_nodes: 0
nodes: 65536
free_nodes: 65024
springs: 195584
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28830
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 56110.71989612977
energy: 7967.037322964187
energy_per_spring: 0.040734606731451385
max_force: 0.20616392372777304
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.062e-01."
wall_seconds: 95.789185851
timing:
  network_build_seconds: 0.013188189
  preprocessor_seconds: 0.005808864
  evaluation_seconds: 38.79137302699973
  line_search_seconds: 0
  minimizer_other_seconds: 56.98776935400027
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
