seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 3
lx: 512
ly: 187
vacancies: 0
discarded_nodes: 0
nodes: 95744
free_nodes: 95232
springs: 286208
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 29190
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 81756.82165580834
energy: 11559.962900312123
energy_per_spring: 0.04039007609959233
max_force: 0.17187551685245364
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.719e-01."
wall_seconds: 143.556823495
timing:
  network_build_seconds: 0.009853791
  preprocessor_seconds: 0.00966758
  evaluation_seconds: 46.119048890999935
  line_search_seconds: 0
  minimizer_other_seconds: 97.41504464200007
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
