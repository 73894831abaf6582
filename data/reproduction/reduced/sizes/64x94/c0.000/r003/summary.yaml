seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 3
lx: 64
ly: 94
vacancies: 0
discarded_nodes: 0
nodes: 6016
free_nodes: 5952
springs: 17920
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 13589
restarts: 0
evaluations: 14150
gradient_evaluations: 14150
initial_energy: 5047.8727949099175
energy: 695.8700007580462
energy_per_spring: 0.038832031292301686
max_force: 7.413720185325823e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 7.414e-07 < 1.0e-06."
wall_seconds: 2.820115953
timing:
  network_build_seconds: 0.000458616
  preprocessor_seconds: 0.000693207
  evaluation_seconds: 1.2812826210000046
  line_search_seconds: 0
  minimizer_other_seconds: 1.5379151709999956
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
