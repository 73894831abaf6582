seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 1
lx: 256
ly: 187
vacancies: 0
discarded_nodes: 0
nodes: 47872
free_nodes: 47616
springs: 143104
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28719
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 40915.31002686754
energy: 5825.226381096367
energy_per_spring: 0.04070624427756294
max_force: 0.09346903030445411
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 9.347e-02."
wall_seconds: 53.630586671
timing:
  network_build_seconds: 0.003943977
  preprocessor_seconds: 0.008001308
  evaluation_seconds: 18.011139921999867
  line_search_seconds: 0
  minimizer_other_seconds: 35.60818956100013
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
