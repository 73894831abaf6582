seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 2
lx: 64
ly: 48
vacancies: 0
discarded_nodes: 0
nodes: 3072
free_nodes: 3008
springs: 9088
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 7665
restarts: 0
evaluations: 8146
gradient_evaluations: 8146
initial_energy: 2688.4907494746453
energy: 375.5843668489419
energy_per_spring: 0.041327505155033216
max_force: 9.532017823943306e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.532e-07 < 1.0e-06."
wall_seconds: 0.830676379
timing:
  network_build_seconds: 0.000222871
  preprocessor_seconds: 0.000438768
  evaluation_seconds: 0.40773884600000077
  line_search_seconds: 0
  minimizer_other_seconds: 0.42226462299999923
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
