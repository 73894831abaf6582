seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 1
lx: 64
ly: 48
vacancies: 0
discarded_nodes: 0
nodes: 3072
free_nodes: 3008
springs: 9088
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 8145
restarts: 0
evaluations: 8639
gradient_evaluations: 8639
initial_energy: 2662.505028626675
energy: 413.8924939192816
energy_per_spring: 0.04554274801048433
max_force: 9.141290984726602e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.141e-07 < 1.0e-06."
wall_seconds: 0.891592288
timing:
  network_build_seconds: 0.000266052
  preprocessor_seconds: 0.000522034
  evaluation_seconds: 0.44332957299999903
  line_search_seconds: 0
  minimizer_other_seconds: 0.44754318900000095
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
