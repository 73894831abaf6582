seed: 5797893231614410633
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.3
realization: 5
lx: 256
ly: 192
vacancies: 14746
discarded_nodes: 63
nodes: 34343
free_nodes: 34164
springs: 72066
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27251
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20805.96071740019
energy: 1327.602034418066
energy_per_spring: 0.01842203028360206
max_force: 0.03420047547303906
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.420e-02."
wall_seconds: 29.992686145
timing:
  network_build_seconds: 0.00429506
  preprocessor_seconds: 0.001333274
  evaluation_seconds: 10.320130494999994
  line_search_seconds: 0
  minimizer_other_seconds: 19.669947231000005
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
