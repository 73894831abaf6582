seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 0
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
iterations: 28867
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 27994.240763793223
energy: 3940.277728015996
energy_per_spring: 0.04029243422791227
max_force: 0.46462053425158945
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.646e-01."
wall_seconds: 39.711601422
timing:
  network_build_seconds: 0.009685533
  preprocessor_seconds: 0.030204317
  evaluation_seconds: 18.511852848000032
  line_search_seconds: 0
  minimizer_other_seconds: 21.167739102999967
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
