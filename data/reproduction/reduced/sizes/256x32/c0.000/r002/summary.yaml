seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 2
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
iterations: 12651
restarts: 0
evaluations: 13503
gradient_evaluations: 13503
initial_energy: 7142.411522321024
energy: 1024.3637234817922
energy_per_spring: 0.04256830632819948
max_force: 9.246440416110779e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.246e-07 < 1.0e-06."
wall_seconds: 5.157195066
timing:
  network_build_seconds: 0.000888395
  preprocessor_seconds: 0.000878496
  evaluation_seconds: 2.6833449820000004
  line_search_seconds: 0
  minimizer_other_seconds: 2.472660039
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
