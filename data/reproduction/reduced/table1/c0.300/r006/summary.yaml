seed: 15348993525783973231
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.3
realization: 6
lx: 256
ly: 192
vacancies: 14746
discarded_nodes: 45
nodes: 34361
free_nodes: 34186
springs: 72140
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28868
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20327.355788073022
energy: 1345.8494234015623
energy_per_spring: 0.01865607739675024
max_force: 0.027045956300060948
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.705e-02."
wall_seconds: 31.018351187
timing:
  network_build_seconds: 0.004262047
  preprocessor_seconds: 0.001276818
  evaluation_seconds: 10.29604001200002
  line_search_seconds: 0
  minimizer_other_seconds: 20.71976566399998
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
