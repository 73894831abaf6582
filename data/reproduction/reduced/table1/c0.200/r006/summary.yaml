seed: 1509903676880084441
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.2
realization: 6
lx: 256
ly: 192
vacancies: 9830
discarded_nodes: 3
nodes: 39319
free_nodes: 39115
springs: 94052
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28367
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 27352.15924121655
energy: 2404.6105482189373
energy_per_spring: 0.02556681993172859
max_force: 0.23232608702876784
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.323e-01."
wall_seconds: 40.136250007
timing:
  network_build_seconds: 0.004222792
  preprocessor_seconds: 0.00214237
  evaluation_seconds: 14.200548522000092
  line_search_seconds: 0
  minimizer_other_seconds: 25.931684490999906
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
