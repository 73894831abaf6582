seed: 11591577669045363873
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.49
realization: 8
lx: 256
ly: 192
vacancies: 24084
discarded_nodes: 3764
nodes: 21304
free_nodes: 21168
springs: 33816
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27357
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 9874.87723692818
energy: 423.9206484461166
energy_per_spring: 0.012536096772123155
max_force: 0.0006223541143529736
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 6.224e-04."
wall_seconds: 19.530217248
timing:
  network_build_seconds: 0.004527057
  preprocessor_seconds: 0.00124101
  evaluation_seconds: 5.607706733000029
  line_search_seconds: 0
  minimizer_other_seconds: 13.920369647999973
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
