seed: 13172417138310119281
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.47
realization: 4
lx: 256
ly: 192
vacancies: 23101
discarded_nodes: 3175
nodes: 22876
free_nodes: 22741
springs: 37476
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28625
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 10632.667427910481
energy: 492.2371397157275
energy_per_spring: 0.013134729952922603
max_force: 0.000141979772376781
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.420e-04."
wall_seconds: 18.053733172
timing:
  network_build_seconds: 0.004431838
  preprocessor_seconds: 0.001006117
  evaluation_seconds: 5.273068039000003
  line_search_seconds: 0
  minimizer_other_seconds: 12.778946922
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
