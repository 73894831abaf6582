seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 1
lx: 64
ly: 94
vacancies: 0
discarded_nodes: 0
nodes: 6016
free_nodes: 5952
springs: 17920
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 15262
restarts: 0
evaluations: 15969
gradient_evaluations: 15969
initial_energy: 5166.247436279416
energy: 775.7714772281901
energy_per_spring: 0.04329081904175168
max_force: 9.194107553622821e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.194e-07 < 1.0e-06."
wall_seconds: 3.395300938
timing:
  network_build_seconds: 0.000486327
  preprocessor_seconds: 0.001204601
  evaluation_seconds: 1.5656550689999993
  line_search_seconds: 0
  minimizer_other_seconds: 1.8281801640000006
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
