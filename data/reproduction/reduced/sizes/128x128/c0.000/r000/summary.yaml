seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 0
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
iterations: 28712
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 13952.74159421588
energy: 1965.1430312726607
energy_per_spring: 0.040190261601616914
max_force: 0.004093191745520974
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.093e-03."
wall_seconds: 17.452882598
timing:
  network_build_seconds: 0.004781697
  preprocessor_seconds: 0.014178928
  evaluation_seconds: 6.318501738000014
  line_search_seconds: 0
  minimizer_other_seconds: 11.119043468999985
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
