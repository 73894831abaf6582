seed: 16007724117544991636
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.47
realization: 6
lx: 256
ly: 192
vacancies: 23101
discarded_nodes: 2774
nodes: 23277
free_nodes: 23148
springs: 38099
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28394
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 10725.210304822764
energy: 508.4126911142074
energy_per_spring: 0.013344515370855072
max_force: 0.0012380489905258968
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.238e-03."
wall_seconds: 18.507211773
timing:
  network_build_seconds: 0.004317552
  preprocessor_seconds: 0.000648774
  evaluation_seconds: 5.665075535999992
  line_search_seconds: 0
  minimizer_other_seconds: 12.840699959000009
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
