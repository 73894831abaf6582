seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 0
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
iterations: 24821
restarts: 0
evaluations: 25823
gradient_evaluations: 25823
initial_energy: 10309.738906013888
energy: 1458.9372668170543
energy_per_spring: 0.040706954989315126
max_force: 8.48373960860016e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 8.484e-07 < 1.0e-06."
wall_seconds: 13.068828416
timing:
  network_build_seconds: 0.004852871
  preprocessor_seconds: 0.015383678
  evaluation_seconds: 6.025588432999972
  line_search_seconds: 0
  minimizer_other_seconds: 7.026962488000028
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
