seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 3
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
iterations: 5469
restarts: 0
evaluations: 5704
gradient_evaluations: 5704
initial_energy: 6755.249594359385
energy: 1013.5052773257305
energy_per_spring: 0.04211707435695356
max_force: 7.621701905158318e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 7.622e-07 < 1.0e-06."
wall_seconds: 1.626327228
timing:
  network_build_seconds: 0.00062622
  preprocessor_seconds: 0.000786372
  evaluation_seconds: 0.7260489130000003
  line_search_seconds: 0
  minimizer_other_seconds: 0.8991974669999998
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
