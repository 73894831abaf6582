seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 0
lx: 512
ly: 96
vacancies: 0
discarded_nodes: 0
nodes: 49152
free_nodes: 48640
springs: 146432
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28268
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 42202.86437427732
energy: 5992.639552025188
energy_per_spring: 0.04092438505261956
max_force: 0.09769024945027682
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 9.769e-02."
wall_seconds: 51.250530685
timing:
  network_build_seconds: 0.018854865
  preprocessor_seconds: 0.059246792
  evaluation_seconds: 17.613972135999962
  line_search_seconds: 0
  minimizer_other_seconds: 33.57411616000003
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
