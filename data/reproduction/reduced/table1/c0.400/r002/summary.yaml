seed: 9839527307145782252
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.4
realization: 2
lx: 256
ly: 192
vacancies: 19661
discarded_nodes: 582
nodes: 28909
free_nodes: 28746
springs: 52540
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27831
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 15005.320850226637
energy: 785.861890905819
energy_per_spring: 0.014957401806353616
max_force: 0.07967060007432715
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 7.967e-02."
wall_seconds: 23.892960266
timing:
  network_build_seconds: 0.004111885
  preprocessor_seconds: 0.000942366
  evaluation_seconds: 7.512614429000027
  line_search_seconds: 0
  minimizer_other_seconds: 16.37828188399997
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
