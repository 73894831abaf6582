seed: 7137975664835915446
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.2
realization: 2
lx: 256
ly: 192
vacancies: 9830
discarded_nodes: 7
nodes: 39315
free_nodes: 39102
springs: 93991
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28867
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 26636.611996833515
energy: 2361.3084602272697
energy_per_spring: 0.025122708134047617
max_force: 0.07615720068824172
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 7.616e-02."
wall_seconds: 33.105845855
timing:
  network_build_seconds: 0.003848117
  preprocessor_seconds: 0.001355296
  evaluation_seconds: 8.456482833000049
  line_search_seconds: 0
  minimizer_other_seconds: 24.646569392999954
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
