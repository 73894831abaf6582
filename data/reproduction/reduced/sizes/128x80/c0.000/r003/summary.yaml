seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 3
lx: 128
ly: 80
vacancies: 0
discarded_nodes: 0
nodes: 10240
free_nodes: 10112
springs: 30464
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 15289
restarts: 0
evaluations: 15936
gradient_evaluations: 15936
initial_energy: 8562.38987706605
energy: 1244.8793981426456
energy_per_spring: 0.04086395083188832
max_force: 9.525033042283998e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.525e-07 < 1.0e-06."
wall_seconds: 7.123399706
timing:
  network_build_seconds: 0.001140491
  preprocessor_seconds: 0.000510002
  evaluation_seconds: 3.468628767999995
  line_search_seconds: 0
  minimizer_other_seconds: 3.6537968110000048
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
