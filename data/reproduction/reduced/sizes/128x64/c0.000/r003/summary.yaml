seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 3
lx: 128
ly: 64
vacancies: 0
discarded_nodes: 0
nodes: 8192
free_nodes: 8064
springs: 24320
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 10998
restarts: 0
evaluations: 11420
gradient_evaluations: 11420
initial_energy: 6827.882296503406
energy: 1011.2507229002156
energy_per_spring: 0.041581033013989126
max_force: 9.60337307547715e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.603e-07 < 1.0e-06."
wall_seconds: 3.093426609
timing:
  network_build_seconds: 0.000791823
  preprocessor_seconds: 0.00110335
  evaluation_seconds: 1.1903302010000012
  line_search_seconds: 0
  minimizer_other_seconds: 1.9016593579999987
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
