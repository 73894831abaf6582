seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 1
lx: 128
ly: 64
vacancies: 0
discarded_nodes: 0
nodes: 8192
free_nodes: 8064
springs: 24320
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 13515
restarts: 0
evaluations: 14433
gradient_evaluations: 14433
initial_energy: 7001.708977954838
energy: 1012.0950766665966
energy_per_spring: 0.041615751507672556
max_force: 6.796479179657644e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 6.796e-07 < 1.0e-06."
wall_seconds: 3.489035304
timing:
  network_build_seconds: 0.000658631
  preprocessor_seconds: 0.001119631
  evaluation_seconds: 1.252785762
  line_search_seconds: 0
  minimizer_other_seconds: 2.234844101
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
