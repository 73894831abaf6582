seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 2
lx: 128
ly: 48
vacancies: 0
discarded_nodes: 0
nodes: 6144
free_nodes: 6016
springs: 18176
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 19472
restarts: 0
evaluations: 20870
gradient_evaluations: 20870
initial_energy: 5423.825404047712
energy: 762.9254297865161
energy_per_spring: 0.041974330423994066
max_force: 9.91984428145437e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.920e-07 < 1.0e-06."
wall_seconds: 4.472493364
timing:
  network_build_seconds: 0.000501937
  preprocessor_seconds: 0.000557141
  evaluation_seconds: 2.0874320159999935
  line_search_seconds: 0
  minimizer_other_seconds: 2.3842491870000067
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
