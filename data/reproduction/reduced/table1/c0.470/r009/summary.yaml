seed: 2608199038818507446
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.47
realization: 9
lx: 256
ly: 192
vacancies: 23101
discarded_nodes: 2577
nodes: 23474
free_nodes: 23335
springs: 38375
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28675
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 10734.165207685464
energy: 496.31809144441854
energy_per_spring: 0.01293337046109234
max_force: 9.237665710547036e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 9.238e-05."
wall_seconds: 21.162107657
timing:
  network_build_seconds: 0.005382961
  preprocessor_seconds: 0.001861931
  evaluation_seconds: 6.532821529999975
  line_search_seconds: 0
  minimizer_other_seconds: 14.626712345000026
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
