seed: 8935270633676808458
experiment_seed: 2002
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 7
lx: 256
ly: 192
vacancies: 0
discarded_nodes: 0
nodes: 49152
free_nodes: 48896
springs: 146944
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27904
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 42122.15584929256
energy: 6023.648017382665
energy_per_spring: 0.04099281370714466
max_force: 0.6081792616726558
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 6.082e-01."
wall_seconds: 50.688534842
timing:
  network_build_seconds: 0.003705829
  preprocessor_seconds: 0.004507028
  evaluation_seconds: 16.55850010900003
  line_search_seconds: 0
  minimizer_other_seconds: 34.12299747199997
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
