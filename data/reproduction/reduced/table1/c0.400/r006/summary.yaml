seed: 16336976284252711655
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.4
realization: 6
lx: 256
ly: 192
vacancies: 19661
discarded_nodes: 384
nodes: 29107
free_nodes: 28952
springs: 52472
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28167
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 15283.695850650256
energy: 790.42523137122
energy_per_spring: 0.015063752694222061
max_force: 0.0786961359537067
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 7.870e-02."
wall_seconds: 32.036946426
timing:
  network_build_seconds: 0.005350569
  preprocessor_seconds: 0.001148996
  evaluation_seconds: 11.574752738999983
  line_search_seconds: 0
  minimizer_other_seconds: 20.459565160000018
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
