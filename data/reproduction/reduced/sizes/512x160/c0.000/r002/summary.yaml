seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 2
lx: 512
ly: 160
vacancies: 0
discarded_nodes: 0
nodes: 81920
free_nodes: 81408
springs: 244736
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28883
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 70293.63462845208
energy: 10008.483526709357
energy_per_spring: 0.04089501964038538
max_force: 0.5688777645237671
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 5.689e-01."
wall_seconds: 115.218369989
timing:
  network_build_seconds: 0.006334926
  preprocessor_seconds: 0.003141083
  evaluation_seconds: 43.97339019999979
  line_search_seconds: 0
  minimizer_other_seconds: 71.2339401220002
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
