seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 3
lx: 256
ly: 160
vacancies: 0
discarded_nodes: 0
nodes: 40960
free_nodes: 40704
springs: 122368
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28715
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 34665.3738594826
energy: 4957.087818689221
energy_per_spring: 0.04050967425053299
max_force: 0.033160869894582126
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.316e-02."
wall_seconds: 56.795218802
timing:
  network_build_seconds: 0.003012851
  preprocessor_seconds: 0.002239664
  evaluation_seconds: 26.490453600999977
  line_search_seconds: 0
  minimizer_other_seconds: 30.300321742000023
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
