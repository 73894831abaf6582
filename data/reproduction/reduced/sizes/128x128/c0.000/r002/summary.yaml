seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 2
lx: 128
ly: 128
vacancies: 0
discarded_nodes: 0
nodes: 16384
free_nodes: 16256
springs: 48896
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28199
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 14087.587986317396
energy: 1981.2804234654793
energy_per_spring: 0.040520296618649365
max_force: 0.16520366894220664
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.652e-01."
wall_seconds: 16.453786779
timing:
  network_build_seconds: 0.001599756
  preprocessor_seconds: 0.001738699
  evaluation_seconds: 6.444404210000016
  line_search_seconds: 0
  minimizer_other_seconds: 10.006996109999985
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
