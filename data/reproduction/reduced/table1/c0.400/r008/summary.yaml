seed: 13040965475147449522
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.4
realization: 8
lx: 256
ly: 192
vacancies: 19661
discarded_nodes: 436
nodes: 29055
free_nodes: 28888
springs: 52456
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28526
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 14560.1156366516
energy: 781.4494414878618
energy_per_spring: 0.01489723656946511
max_force: 0.004076011182476913
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.076e-03."
wall_seconds: 30.830802483
timing:
  network_build_seconds: 0.004901614
  preprocessor_seconds: 0.00116113
  evaluation_seconds: 9.887723082000038
  line_search_seconds: 0
  minimizer_other_seconds: 20.94031372499996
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
