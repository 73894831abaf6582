seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 2
lx: 64
ly: 64
vacancies: 0
discarded_nodes: 0
nodes: 4096
free_nodes: 4032
springs: 12160
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 13417
restarts: 0
evaluations: 14095
gradient_evaluations: 14095
initial_energy: 3552.5976214840994
energy: 497.80543980068927
energy_per_spring: 0.040937947352030365
max_force: 9.942170006438378e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.942e-07 < 1.0e-06."
wall_seconds: 2.05873186
timing:
  network_build_seconds: 0.000351403
  preprocessor_seconds: 0.000418148
  evaluation_seconds: 1.0014278100000007
  line_search_seconds: 0
  minimizer_other_seconds: 1.0566929569999994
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
