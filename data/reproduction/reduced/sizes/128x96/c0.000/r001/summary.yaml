seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 1
lx: 128
ly: 96
vacancies: 0
discarded_nodes: 0
nodes: 12288
free_nodes: 12160
springs: 36608
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 22327
restarts: 0
evaluations: 23934
gradient_evaluations: 23934
initial_energy: 10406.973204979266
energy: 1505.8578758939668
energy_per_spring: 0.041134666627348306
max_force: 8.068351620982295e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 8.068e-07 < 1.0e-06."
wall_seconds: 9.819470716
timing:
  network_build_seconds: 0.001009624
  preprocessor_seconds: 0.00161189
  evaluation_seconds: 3.999716693999987
  line_search_seconds: 0
  minimizer_other_seconds: 5.817638483000012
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
