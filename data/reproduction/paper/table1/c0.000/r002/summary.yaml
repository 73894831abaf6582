seed: 8840986381651497845
experiment_seed: 2002
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 2
lx: 1024
ly: 768
vacancies: 0
discarded_nodes: 0
nodes: 786432
free_nodes: 785408
springs: 2357248
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 29169
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 672155.7213522551
energy: 98623.18362993462
energy_per_spring: 0.04183827226916074
max_force: 0.4625195620736231
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.625e-01."
wall_seconds: 1146.662869288
timing:
  network_build_seconds: 0.080555795
  preprocessor_seconds: 0.092672224
  evaluation_seconds: 300.09699062400074
  line_search_seconds: 0
  minimizer_other_seconds: 846.3153914169993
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
