seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 1
lx: 256
ly: 64
vacancies: 0
discarded_nodes: 0
nodes: 16384
free_nodes: 16128
springs: 48640
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 16306
restarts: 0
evaluations: 17296
gradient_evaluations: 17296
initial_energy: 13688.487112578114
energy: 2005.9026207847473
energy_per_spring: 0.04123977427600221
max_force: 9.777878749103741e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.778e-07 < 1.0e-06."
wall_seconds: 12.228128866
timing:
  network_build_seconds: 0.001879314
  preprocessor_seconds: 0.002468706
  evaluation_seconds: 6.2788973289999905
  line_search_seconds: 0
  minimizer_other_seconds: 5.94606702100001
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
