seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 0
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
iterations: 11135
restarts: 0
evaluations: 11607
gradient_evaluations: 11607
initial_energy: 3613.23313527344
energy: 493.85118097236943
energy_per_spring: 0.040612761593122486
max_force: 8.804377547161346e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 8.804e-07 < 1.0e-06."
wall_seconds: 1.749839598
timing:
  network_build_seconds: 0.001291595
  preprocessor_seconds: 0.004775316
  evaluation_seconds: 0.8401848300000013
  line_search_seconds: 0
  minimizer_other_seconds: 0.9043949289999987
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
