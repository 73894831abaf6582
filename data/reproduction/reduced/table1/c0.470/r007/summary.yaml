seed: 13584894794524944240
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.47
realization: 7
lx: 256
ly: 192
vacancies: 23101
discarded_nodes: 2777
nodes: 23274
free_nodes: 23137
springs: 38030
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28732
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 10902.160007786899
energy: 491.28993831131146
energy_per_spring: 0.012918483784152286
max_force: 0.0016422659846723753
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.642e-03."
wall_seconds: 19.186092318
timing:
  network_build_seconds: 0.004283187
  preprocessor_seconds: 0.000941275
  evaluation_seconds: 5.901751315999977
  line_search_seconds: 0
  minimizer_other_seconds: 13.282584489000023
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
