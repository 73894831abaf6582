seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 0
lx: 128
ly: 187
vacancies: 0
discarded_nodes: 0
nodes: 23936
free_nodes: 23808
springs: 71552
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28844
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20313.265912180654
energy: 2849.2179027696807
energy_per_spring: 0.03982024126187501
max_force: 0.022981554325791853
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.298e-02."
wall_seconds: 31.255781602
timing:
  network_build_seconds: 0.009830156
  preprocessor_seconds: 0.035269358
  evaluation_seconds: 13.714240297999977
  line_search_seconds: 0
  minimizer_other_seconds: 17.503765620000024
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
