seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 2
lx: 512
ly: 64
vacancies: 0
discarded_nodes: 0
nodes: 32768
free_nodes: 32256
springs: 97280
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28174
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 27929.414722213463
energy: 4012.9282997497153
energy_per_spring: 0.041251318870782434
max_force: 0.16316982586342096
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.632e-01."
wall_seconds: 35.400789292
timing:
  network_build_seconds: 0.002703006
  preprocessor_seconds: 0.002363247
  evaluation_seconds: 13.277760341999903
  line_search_seconds: 0
  minimizer_other_seconds: 22.1191615170001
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
