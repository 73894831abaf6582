seed: 17974612444015525975
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.4
realization: 4
lx: 256
ly: 192
vacancies: 19661
discarded_nodes: 472
nodes: 29019
free_nodes: 28860
springs: 52573
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28038
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 14753.4528100792
energy: 775.0648389008609
energy_per_spring: 0.01474264049799062
max_force: 0.026172617302923307
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.617e-02."
wall_seconds: 26.95577028
timing:
  network_build_seconds: 0.004188178
  preprocessor_seconds: 0.001207027
  evaluation_seconds: 8.679519174000024
  line_search_seconds: 0
  minimizer_other_seconds: 18.273719340999975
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
