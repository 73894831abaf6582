seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 0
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
iterations: 28816
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 70514.30407169079
energy: 10020.959452143888
energy_per_spring: 0.040945996715415336
max_force: 0.14324302833415822
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.432e-01."
wall_seconds: 149.811414145
timing:
  network_build_seconds: 0.030083348
  preprocessor_seconds: 0.076064917
  evaluation_seconds: 65.31289327199997
  line_search_seconds: 0
  minimizer_other_seconds: 84.40999392700004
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
