seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 2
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
iterations: 28161
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 10447.959452671626
energy: 1478.9605809322516
energy_per_spring: 0.041265641209047195
max_force: 0.0002107148568407935
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.107e-04."
wall_seconds: 15.754111752
timing:
  network_build_seconds: 0.001202739
  preprocessor_seconds: 0.002041259
  evaluation_seconds: 7.858950521000002
  line_search_seconds: 0
  minimizer_other_seconds: 7.892501625999998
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
