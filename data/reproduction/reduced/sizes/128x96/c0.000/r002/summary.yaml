seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 2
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
iterations: 28134
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 10663.512115936326
energy: 1511.9056780152277
energy_per_spring: 0.04129987101221667
max_force: 0.0002170857173417473
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.171e-04."
wall_seconds: 12.068846536
timing:
  network_build_seconds: 0.000949611
  preprocessor_seconds: 0.001222294
  evaluation_seconds: 4.957933186999991
  line_search_seconds: 0
  minimizer_other_seconds: 7.109240543000009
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
