seed: 17942431108424145858
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.3
realization: 7
lx: 256
ly: 192
vacancies: 14746
discarded_nodes: 53
nodes: 34353
free_nodes: 34167
springs: 72059
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 26630
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 21636.637578902355
energy: 1376.0396492736274
energy_per_spring: 0.01909601367315155
max_force: 0.2032988463496448
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.033e-01."
wall_seconds: 28.981889601
timing:
  network_build_seconds: 0.004148372
  preprocessor_seconds: 0.002168309
  evaluation_seconds: 10.059444192999958
  line_search_seconds: 0
  minimizer_other_seconds: 18.91894909600004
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
