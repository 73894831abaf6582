seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 2
lx: 256
ly: 160
vacancies: 0
discarded_nodes: 0
nodes: 40960
free_nodes: 40704
springs: 122368
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28217
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 35049.95583850721
energy: 4926.034762202032
energy_per_spring: 0.040255906464124865
max_force: 0.42802587928543395
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.280e-01."
wall_seconds: 64.613017807
timing:
  network_build_seconds: 0.007049433
  preprocessor_seconds: 0.001956309
  evaluation_seconds: 29.50390535900023
  line_search_seconds: 0
  minimizer_other_seconds: 35.10463013599977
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
