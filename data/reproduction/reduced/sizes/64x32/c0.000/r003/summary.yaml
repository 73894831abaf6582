seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 3
lx: 64
ly: 32
vacancies: 0
discarded_nodes: 0
nodes: 2048
free_nodes: 1984
springs: 6016
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 3181
restarts: 0
evaluations: 3302
gradient_evaluations: 3302
initial_energy: 1737.6774849825083
energy: 252.27026596869993
energy_per_spring: 0.041933222401712086
max_force: 7.12404264796053e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 7.124e-07 < 1.0e-06."
wall_seconds: 0.277439011
timing:
  network_build_seconds: 0.000153779
  preprocessor_seconds: 0.000298222
  evaluation_seconds: 0.1437172859999997
  line_search_seconds: 0
  minimizer_other_seconds: 0.1332486920000003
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
