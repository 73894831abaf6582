seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 3
lx: 64
ly: 80
vacancies: 0
discarded_nodes: 0
nodes: 5120
free_nodes: 5056
springs: 15232
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 12510
restarts: 0
evaluations: 12991
gradient_evaluations: 12991
initial_energy: 4292.790887007568
energy: 591.6764966403506
energy_per_spring: 0.03884430781514907
max_force: 6.44305106205223e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 6.443e-07 < 1.0e-06."
wall_seconds: 2.329295405
timing:
  network_build_seconds: 0.000415875
  preprocessor_seconds: 0.000471249
  evaluation_seconds: 1.0633781089999998
  line_search_seconds: 0
  minimizer_other_seconds: 1.2652130280000002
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
