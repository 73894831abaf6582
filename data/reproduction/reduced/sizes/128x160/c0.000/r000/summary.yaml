seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 0
lx: 128
ly: 160
vacancies: 0
discarded_nodes: 0
nodes: 20480
free_nodes: 20352
springs: 61184
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28838
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 17389.478518126863
energy: 2450.5474325733135
energy_per_spring: 0.04005209585142053
max_force: 0.07593374322279645
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 7.593e-02."
wall_seconds: 18.735945749
timing:
  network_build_seconds: 0.005818271
  preprocessor_seconds: 0.017304752
  evaluation_seconds: 6.148588547999962
  line_search_seconds: 0
  minimizer_other_seconds: 12.568905126000038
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
