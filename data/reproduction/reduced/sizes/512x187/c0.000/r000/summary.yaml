seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 0
lx: 512
ly: 187
vacancies: 0
discarded_nodes: 0
nodes: 95744
free_nodes: 95232
springs: 286208
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28841
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 82185.42023557087
energy: 11687.03236082036
energy_per_spring: 0.040834052020979006
max_force: 0.44122346698060616
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.412e-01."
wall_seconds: 118.883352419
timing:
  network_build_seconds: 0.053716725
  preprocessor_seconds: 0.131639856
  evaluation_seconds: 36.37655334499995
  line_search_seconds: 0
  minimizer_other_seconds: 82.36751505500006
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
