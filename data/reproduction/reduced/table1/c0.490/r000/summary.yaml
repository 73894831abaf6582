seed: 2450857875443200688
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.49
realization: 0
lx: 256
ly: 192
vacancies: 24084
discarded_nodes: 4543
nodes: 20525
free_nodes: 20400
springs: 32699
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28576
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 9271.480030426539
energy: 401.7850285286156
energy_per_spring: 0.012287379691385535
max_force: 0.0005397314447636303
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 5.397e-04."
wall_seconds: 16.625091211
timing:
  network_build_seconds: 0.004600716
  preprocessor_seconds: 0.001010095
  evaluation_seconds: 4.997851861000018
  line_search_seconds: 0
  minimizer_other_seconds: 11.625488207999982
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
