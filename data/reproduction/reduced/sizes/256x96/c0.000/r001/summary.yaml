seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 1
lx: 256
ly: 96
vacancies: 0
discarded_nodes: 0
nodes: 24576
free_nodes: 24320
springs: 73216
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28582
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20667.055472792217
energy: 2982.4177572162557
energy_per_spring: 0.04073450826617482
max_force: 5.511803701002682e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 5.512e-05."
wall_seconds: 27.622413879
timing:
  network_build_seconds: 0.002029757
  preprocessor_seconds: 0.005872694
  evaluation_seconds: 10.946404529000029
  line_search_seconds: 0
  minimizer_other_seconds: 16.668808219999974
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
