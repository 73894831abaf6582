seed: 9122158650438653794
experiment_seed: 2002
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 0
lx: 512
ly: 384
vacancies: 0
discarded_nodes: 0
nodes: 196608
free_nodes: 196096
springs: 588800
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28980
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 167960.17623088017
energy: 24375.349913267237
energy_per_spring: 0.04139835243421745
max_force: 0.6972411931597814
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 6.972e-01."
wall_seconds: 269.703438461
timing:
  network_build_seconds: 0.084399122
  preprocessor_seconds: 0.295683995
  evaluation_seconds: 74.37803067799983
  line_search_seconds: 0
  minimizer_other_seconds: 195.00750318600018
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
