seed: 5374083049911817786
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.47
realization: 8
lx: 256
ly: 192
vacancies: 23101
discarded_nodes: 2569
nodes: 23482
free_nodes: 23343
springs: 38465
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28600
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 11210.56147756061
energy: 512.7074469028652
energy_per_spring: 0.013329193992015213
max_force: 0.0037291471480078234
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.729e-03."
wall_seconds: 19.419009473
timing:
  network_build_seconds: 0.004452596
  preprocessor_seconds: 0.000961714
  evaluation_seconds: 5.544177790000009
  line_search_seconds: 0
  minimizer_other_seconds: 13.87286572499999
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
