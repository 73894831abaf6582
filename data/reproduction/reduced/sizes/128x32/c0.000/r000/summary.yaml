seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 0
lx: 128
ly: 32
vacancies: 0
discarded_nodes: 0
nodes: 4096
free_nodes: 3968
springs: 12032
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 6953
restarts: 0
evaluations: 7233
gradient_evaluations: 7233
initial_energy: 3578.349647925804
energy: 516.6939861025253
energy_per_spring: 0.042943316664106154
max_force: 8.783777046272867e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 8.784e-07 < 1.0e-06."
wall_seconds: 1.414422938
timing:
  network_build_seconds: 0.001592183
  preprocessor_seconds: 0.005665153
  evaluation_seconds: 0.7397658389999993
  line_search_seconds: 0
  minimizer_other_seconds: 0.6684681480000008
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
