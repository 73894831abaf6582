seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 0
lx: 256
ly: 32
vacancies: 0
discarded_nodes: 0
nodes: 8192
free_nodes: 7936
springs: 24064
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 9755
restarts: 0
evaluations: 10259
gradient_evaluations: 10259
initial_energy: 6989.22459801513
energy: 1026.7062896326793
energy_per_spring: 0.042665653658272906
max_force: 9.857690319303725e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.858e-07 < 1.0e-06."
wall_seconds: 3.652636829
timing:
  network_build_seconds: 0.002465178
  preprocessor_seconds: 0.008541346
  evaluation_seconds: 1.8168678199999968
  line_search_seconds: 0
  minimizer_other_seconds: 1.826549754000003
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
