seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 0
lx: 64
ly: 48
vacancies: 0
discarded_nodes: 0
nodes: 3072
free_nodes: 3008
springs: 9088
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 9274
restarts: 0
evaluations: 9894
gradient_evaluations: 9894
initial_energy: 2677.331069930169
energy: 377.6676004398542
energy_per_spring: 0.041556734203329025
max_force: 8.359249268341529e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 8.359e-07 < 1.0e-06."
wall_seconds: 1.132009647
timing:
  network_build_seconds: 0.000959439
  preprocessor_seconds: 0.004058954
  evaluation_seconds: 0.5979655639999981
  line_search_seconds: 0
  minimizer_other_seconds: 0.5294869290000019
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
