seed: 1933405586537274251
experiment_seed: 2002
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 6
lx: 512
ly: 384
vacancies: 0
discarded_nodes: 0
nodes: 196608
free_nodes: 196096
springs: 588800
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28225
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 168603.5449589567
energy: 24360.301088180986
energy_per_spring: 0.04137279396769868
max_force: 0.4697655698975819
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.698e-01."
wall_seconds: 270.787475205
timing:
  network_build_seconds: 0.020365564
  preprocessor_seconds: 0.020833186
  evaluation_seconds: 73.12280844999928
  line_search_seconds: 0
  minimizer_other_seconds: 197.61451841900072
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
