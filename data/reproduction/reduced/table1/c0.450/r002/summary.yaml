seed: 13583557369156927582
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.45
realization: 2
lx: 256
ly: 192
vacancies: 22118
discarded_nodes: 1480
nodes: 25554
free_nodes: 25417
springs: 42977
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27952
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 12334.838114587643
energy: 562.3893918081612
energy_per_spring: 0.013085822458714225
max_force: 0.011886165370256697
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.189e-02."
wall_seconds: 23.272331456
timing:
  network_build_seconds: 0.004780486
  preprocessor_seconds: 0.001091237
  evaluation_seconds: 7.080482851000045
  line_search_seconds: 0
  minimizer_other_seconds: 16.189866808999955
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
