seed: 7622808928520479442
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.495
realization: 9
lx: 256
ly: 192
vacancies: 24330
discarded_nodes: 6237
nodes: 18585
free_nodes: 18460
springs: 29217
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28479
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 8211.092304867474
energy: 345.31662451021026
energy_per_spring: 0.011819030855673419
max_force: 0.00021432553574519256
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.143e-04."
wall_seconds: 15.371282526
timing:
  network_build_seconds: 0.004118777
  preprocessor_seconds: 0.000538595
  evaluation_seconds: 4.67477197800002
  line_search_seconds: 0
  minimizer_other_seconds: 10.69551675499998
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
