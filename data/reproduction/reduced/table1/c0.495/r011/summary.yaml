seed: 12695287897068099646
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.495
realization: 11
lx: 256
ly: 192
vacancies: 24330
discarded_nodes: 5072
nodes: 19750
free_nodes: 19620
springs: 31191
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28234
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 9270.966331133237
energy: 369.400479471079
energy_per_spring: 0.01184317525796156
max_force: 0.0009756224487809307
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 9.756e-04."
wall_seconds: 15.720425139
timing:
  network_build_seconds: 0.004208736
  preprocessor_seconds: 0.000677928
  evaluation_seconds: 4.707159353000013
  line_search_seconds: 0
  minimizer_other_seconds: 11.011876396999988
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
