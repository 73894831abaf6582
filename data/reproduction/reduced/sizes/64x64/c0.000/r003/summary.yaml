seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 3
lx: 64
ly: 64
vacancies: 0
discarded_nodes: 0
nodes: 4096
free_nodes: 4032
springs: 12160
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 8755
restarts: 0
evaluations: 9116
gradient_evaluations: 9116
initial_energy: 3414.3276908703456
energy: 473.53661739250975
energy_per_spring: 0.038942156035568234
max_force: 9.226519983585035e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.227e-07 < 1.0e-06."
wall_seconds: 1.313523671
timing:
  network_build_seconds: 0.000369006
  preprocessor_seconds: 0.000387381
  evaluation_seconds: 0.6297607240000009
  line_search_seconds: 0
  minimizer_other_seconds: 0.6831763409999991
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
