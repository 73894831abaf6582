seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 3
lx: 256
ly: 128
vacancies: 0
discarded_nodes: 0
nodes: 32768
free_nodes: 32512
springs: 97792
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28702
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 27737.691174076048
energy: 3990.9841077623246
energy_per_spring: 0.04081094678258267
max_force: 0.1447249029149598
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.447e-01."
wall_seconds: 51.61306974
timing:
  network_build_seconds: 0.002349601
  preprocessor_seconds: 0.001790436
  evaluation_seconds: 25.87130662199985
  line_search_seconds: 0
  minimizer_other_seconds: 25.738242248000148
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
