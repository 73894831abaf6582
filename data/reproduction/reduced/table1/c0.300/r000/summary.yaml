seed: 10715350017276381787
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.3
realization: 0
lx: 256
ly: 192
vacancies: 14746
discarded_nodes: 35
nodes: 34371
free_nodes: 34201
springs: 71991
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 29012
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20362.92776690219
energy: 1363.013263667491
energy_per_spring: 0.01893310641146103
max_force: 0.04123164751762029
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.123e-02."
wall_seconds: 31.568626958
timing:
  network_build_seconds: 0.004469238
  preprocessor_seconds: 0.00237546
  evaluation_seconds: 10.436633589999941
  line_search_seconds: 0
  minimizer_other_seconds: 21.12829885300006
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
