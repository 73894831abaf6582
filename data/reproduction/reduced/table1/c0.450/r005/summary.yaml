seed: 9266139510299136582
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.45
realization: 5
lx: 256
ly: 192
vacancies: 22118
discarded_nodes: 1325
nodes: 25709
free_nodes: 25573
springs: 42975
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 26756
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 12418.992383869267
energy: 553.491663073112
energy_per_spring: 0.01287938715702413
max_force: 0.002437846098441262
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.438e-03."
wall_seconds: 22.717173998
timing:
  network_build_seconds: 0.005859108
  preprocessor_seconds: 0.001102208
  evaluation_seconds: 5.996962170000007
  line_search_seconds: 0
  minimizer_other_seconds: 16.718004985999993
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
