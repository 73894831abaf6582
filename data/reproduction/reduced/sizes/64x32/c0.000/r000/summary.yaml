seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 0
lx: 64
ly: 32
vacancies: 0
discarded_nodes: 0
nodes: 2048
free_nodes: 1984
springs: 6016
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 9443
restarts: 0
evaluations: 10100
gradient_evaluations: 10100
initial_energy: 1843.2134033105685
energy: 260.62790523533903
energy_per_spring: 0.04332245765215077
max_force: 7.85803032143928e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 7.858e-07 < 1.0e-06."
wall_seconds: 0.76211994
timing:
  network_build_seconds: 0.000870391
  preprocessor_seconds: 0.00311317
  evaluation_seconds: 0.3932174730000008
  line_search_seconds: 0
  minimizer_other_seconds: 0.36520042699999916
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
