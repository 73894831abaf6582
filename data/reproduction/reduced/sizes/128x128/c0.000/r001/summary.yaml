seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 1
lx: 128
ly: 128
vacancies: 0
discarded_nodes: 0
nodes: 16384
free_nodes: 16256
springs: 48896
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28260
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 13755.373545610617
energy: 1968.1365889193717
energy_per_spring: 0.04025148455741516
max_force: 0.00015586863045241595
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.559e-04."
wall_seconds: 18.720453295
timing:
  network_build_seconds: 0.001868484
  preprocessor_seconds: 0.002175553
  evaluation_seconds: 7.390366650000006
  line_search_seconds: 0
  minimizer_other_seconds: 11.326937086999996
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
