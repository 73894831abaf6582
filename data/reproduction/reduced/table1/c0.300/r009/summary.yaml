seed: 889020324687679565
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.3
realization: 9
lx: 256
ly: 192
vacancies: 14746
discarded_nodes: 66
nodes: 34340
free_nodes: 34173
springs: 71884
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28275
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20621.633895426938
energy: 1377.5724604736185
energy_per_spring: 0.01916382589273856
max_force: 0.05542306637636671
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 5.542e-02."
wall_seconds: 29.833597298
timing:
  network_build_seconds: 0.004124007
  preprocessor_seconds: 0.001230269
  evaluation_seconds: 9.959021975999992
  line_search_seconds: 0
  minimizer_other_seconds: 19.87199634000001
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
