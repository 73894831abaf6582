seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 3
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
iterations: 21502
restarts: 0
evaluations: 22391
gradient_evaluations: 22391
initial_energy: 10277.075030534414
energy: 1473.474625767053
energy_per_spring: 0.040250071726591265
max_force: 8.324481715060728e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 8.324e-07 < 1.0e-06."
wall_seconds: 9.103269044
timing:
  network_build_seconds: 0.000943388
  preprocessor_seconds: 0.000678248
  evaluation_seconds: 3.7787439779999974
  line_search_seconds: 0
  minimizer_other_seconds: 5.323367813000003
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
