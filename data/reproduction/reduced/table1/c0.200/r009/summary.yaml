seed: 9291444138252751867
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.2
realization: 9
lx: 256
ly: 192
vacancies: 9830
discarded_nodes: 4
nodes: 39318
free_nodes: 39109
springs: 94092
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28819
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 26540.015836175928
energy: 2299.031331951491
energy_per_spring: 0.024433866130505157
max_force: 0.1131953471270159
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.132e-01."
wall_seconds: 37.083557723
timing:
  network_build_seconds: 0.003877151
  preprocessor_seconds: 0.001570842
  evaluation_seconds: 13.22021727600002
  line_search_seconds: 0
  minimizer_other_seconds: 23.860252903999978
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
