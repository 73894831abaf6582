seed: 10152460147719812835
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.45
realization: 4
lx: 256
ly: 192
vacancies: 22118
discarded_nodes: 1519
nodes: 25515
free_nodes: 25369
springs: 42946
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28363
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 12276.421913726997
energy: 600.6712192199349
energy_per_spring: 0.013986662767660198
max_force: 0.00941394525364959
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 9.414e-03."
wall_seconds: 24.263288279
timing:
  network_build_seconds: 0.005948427
  preprocessor_seconds: 0.002223152
  evaluation_seconds: 5.732211009999994
  line_search_seconds: 0
  minimizer_other_seconds: 18.527588891000008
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
