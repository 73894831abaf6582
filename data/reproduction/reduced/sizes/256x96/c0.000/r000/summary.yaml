seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 0
lx: 256
ly: 96
vacancies: 0
discarded_nodes: 0
nodes: 24576
free_nodes: 24320
springs: 73216
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28709
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20747.550126933256
energy: 2959.369286829014
energy_per_spring: 0.040419707261104325
max_force: 0.00017004953272156675
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.700e-04."
wall_seconds: 38.478777247
timing:
  network_build_seconds: 0.006773343
  preprocessor_seconds: 0.023437136
  evaluation_seconds: 20.64150341599999
  line_search_seconds: 0
  minimizer_other_seconds: 17.811934980000014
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
