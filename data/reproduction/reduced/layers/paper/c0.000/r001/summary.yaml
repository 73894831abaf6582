seed: 483497981819770332
experiment_seed: 2004
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0
realization: 1
lx: 256
ly: 768
vacancies: 0
discarded_nodes: 0
nodes: 196608
free_nodes: 196352
springs: 589312
minimizer: paper_lbfgs
threads: 1
lbfgs_rank: 20
iterations: 28052
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 169483.74398699007
energy: 24656.268649201345
energy_per_spring: 0.041839074461747505
max_force: 0.33014892830212855
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.301e-01."
wall_seconds: 280.691363638
timing:
  network_build_seconds: 0.015833667
  preprocessor_seconds: 0.037853692
  evaluation_seconds: 97.72321350500012
  line_search_seconds: 0
  minimizer_other_seconds: 182.90724388199988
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
