seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 3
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
iterations: 28565
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 17399.003227936944
energy: 2458.093315515346
energy_per_spring: 0.040175426835698
max_force: 0.05574115326219745
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 5.574e-02."
wall_seconds: 21.876053866
timing:
  network_build_seconds: 0.001536888
  preprocessor_seconds: 0.001175548
  evaluation_seconds: 8.820994885999955
  line_search_seconds: 0
  minimizer_other_seconds: 13.052644767000046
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
