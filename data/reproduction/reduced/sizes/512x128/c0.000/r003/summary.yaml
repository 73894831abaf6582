seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 3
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
iterations: 29039
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 55931.932003597685
energy: 7913.7733586746
energy_per_spring: 0.040462273798851645
max_force: 1.2427335434243354
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.243e+00."
wall_seconds: 82.901406632
timing:
  network_build_seconds: 0.006725402
  preprocessor_seconds: 0.003281178
  evaluation_seconds: 29.98884730800022
  line_search_seconds: 0
  minimizer_other_seconds: 52.90321131699979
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
