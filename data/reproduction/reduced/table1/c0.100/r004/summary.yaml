seed: 15378224849726412945
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.1
realization: 4
lx: 256
ly: 192
vacancies: 4915
discarded_nodes: 0
nodes: 44237
free_nodes: 44007
springs: 119003
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28906
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 33562.43936574773
energy: 3835.9474417302476
energy_per_spring: 0.03223403982866186
max_force: 0.08208399883865804
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 8.208e-02."
wall_seconds: 46.537313503
timing:
  network_build_seconds: 0.004712838
  preprocessor_seconds: 0.001939027
  evaluation_seconds: 17.971173577000098
  line_search_seconds: 0
  minimizer_other_seconds: 28.562387149999903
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
