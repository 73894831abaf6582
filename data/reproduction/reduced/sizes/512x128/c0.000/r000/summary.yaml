seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 0
lx: 512
ly: 128
vacancies: 0
discarded_nodes: 0
nodes: 65536
free_nodes: 65024
springs: 195584
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28760
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 56150.3647604654
energy: 7995.8129931170315
energy_per_spring: 0.040881733644454715
max_force: 0.661079448907443
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 6.611e-01."
wall_seconds: 127.465783232
timing:
  network_build_seconds: 0.025195351
  preprocessor_seconds: 0.082413098
  evaluation_seconds: 63.32105657199952
  line_search_seconds: 0
  minimizer_other_seconds: 64.05430578100048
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
