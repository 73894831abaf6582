seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 2
lx: 64
ly: 32
vacancies: 0
discarded_nodes: 0
nodes: 2048
free_nodes: 1984
springs: 6016
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 4166
restarts: 0
evaluations: 4407
gradient_evaluations: 4407
initial_energy: 1724.939262633359
energy: 253.5631347004193
energy_per_spring: 0.04214812744355374
max_force: 8.296587088452156e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 8.297e-07 < 1.0e-06."
wall_seconds: 0.351828829
timing:
  network_build_seconds: 0.000176143
  preprocessor_seconds: 0.000338238
  evaluation_seconds: 0.17978816999999983
  line_search_seconds: 0
  minimizer_other_seconds: 0.17152046800000018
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
