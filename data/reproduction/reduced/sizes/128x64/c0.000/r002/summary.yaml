seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 2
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
iterations: 23069
restarts: 1
evaluations: 24652
gradient_evaluations: 24652
initial_energy: 7217.344278104388
energy: 1011.451029923749
energy_per_spring: 0.041589269322522576
max_force: 8.466353986213981e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 8.466e-07 < 1.0e-06."
wall_seconds: 6.122865363
timing:
  network_build_seconds: 0.000619459
  preprocessor_seconds: 0.00055618
  evaluation_seconds: 2.2634579900000076
  line_search_seconds: 0
  minimizer_other_seconds: 3.8585131269999926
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
