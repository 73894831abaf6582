seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 1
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
iterations: 3652
restarts: 0
evaluations: 3826
gradient_evaluations: 3826
initial_energy: 1695.2252098425251
energy: 279.1438538833272
energy_per_spring: 0.046400241669436036
max_force: 9.166568784024776e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.167e-07 < 1.0e-06."
wall_seconds: 0.305716123
timing:
  network_build_seconds: 0.000215406
  preprocessor_seconds: 0.000464766
  evaluation_seconds: 0.15986673699999984
  line_search_seconds: 0
  minimizer_other_seconds: 0.14523862500000015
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
