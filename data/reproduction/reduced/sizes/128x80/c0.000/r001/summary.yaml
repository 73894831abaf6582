seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 1
lx: 128
ly: 80
vacancies: 0
discarded_nodes: 0
nodes: 10240
free_nodes: 10112
springs: 30464
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 22876
restarts: 0
evaluations: 24629
gradient_evaluations: 24629
initial_energy: 8688.353711903696
energy: 1258.540435920425
energy_per_spring: 0.04131238300684168
max_force: 9.868061978807185e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.868e-07 < 1.0e-06."
wall_seconds: 11.074964298
timing:
  network_build_seconds: 0.001172471
  preprocessor_seconds: 0.001424487
  evaluation_seconds: 5.701759294999993
  line_search_seconds: 0
  minimizer_other_seconds: 5.371274863000007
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
