seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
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
wall_seconds: 9.019995714
timing:
  network_build_seconds: 0.00081133
  preprocessor_seconds: 0.000617916
  evaluation_seconds: 4.607983070000007
  line_search_seconds: 0
  minimizer_other_seconds: 4.410904654999994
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
