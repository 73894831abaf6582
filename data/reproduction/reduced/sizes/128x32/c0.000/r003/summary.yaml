seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 3
lx: 128
ly: 32
vacancies: 0
discarded_nodes: 0
nodes: 4096
free_nodes: 3968
springs: 12032
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 4925
restarts: 0
evaluations: 5140
gradient_evaluations: 5140
initial_energy: 3385.134742060082
energy: 515.1978192299542
energy_per_spring: 0.04281896768865976
max_force: 9.540035703012317e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.540e-07 < 1.0e-06."
wall_seconds: 0.916801176
timing:
  network_build_seconds: 0.000444407
  preprocessor_seconds: 0.000402699
  evaluation_seconds: 0.47814850900000005
  line_search_seconds: 0
  minimizer_other_seconds: 0.43800592699999996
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
