seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 1
lx: 256
ly: 32
vacancies: 0
discarded_nodes: 0
nodes: 8192
free_nodes: 7936
springs: 24064
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 8641
restarts: 0
evaluations: 9267
gradient_evaluations: 9267
initial_energy: 6922.573403840964
energy: 1055.2430711795776
energy_per_spring: 0.04385152390207686
max_force: 9.917759052902042e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.918e-07 < 1.0e-06."
wall_seconds: 3.361763837
timing:
  network_build_seconds: 0.000903473
  preprocessor_seconds: 0.001354243
  evaluation_seconds: 1.7317390550000025
  line_search_seconds: 0
  minimizer_other_seconds: 1.6282442229999976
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
