seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 3
lx: 128
ly: 94
vacancies: 0
discarded_nodes: 0
nodes: 12032
free_nodes: 11904
springs: 35840
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 18524
restarts: 0
evaluations: 19289
gradient_evaluations: 19289
initial_energy: 10076.097339177273
energy: 1448.816894360281
energy_per_spring: 0.04042457852567748
max_force: 8.734948208632964e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 8.735e-07 < 1.0e-06."
wall_seconds: 8.258565495
timing:
  network_build_seconds: 0.001269043
  preprocessor_seconds: 0.000892553
  evaluation_seconds: 3.2972725080000056
  line_search_seconds: 0
  minimizer_other_seconds: 4.959877296999993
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
