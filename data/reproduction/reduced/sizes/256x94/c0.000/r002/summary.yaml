seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 2
lx: 256
ly: 94
vacancies: 0
discarded_nodes: 0
nodes: 24064
free_nodes: 23808
springs: 71680
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28107
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20479.231571232733
energy: 2889.8419791843817
energy_per_spring: 0.04031587582567497
max_force: 0.02317208803097621
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.317e-02."
wall_seconds: 26.45174444
timing:
  network_build_seconds: 0.001828198
  preprocessor_seconds: 0.001409217
  evaluation_seconds: 11.318872413999994
  line_search_seconds: 0
  minimizer_other_seconds: 15.130538917000006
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
