seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 0
lx: 256
ly: 48
vacancies: 0
discarded_nodes: 0
nodes: 12288
free_nodes: 12032
springs: 36352
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 14677
restarts: 0
evaluations: 15261
gradient_evaluations: 15261
initial_energy: 10463.865324163387
energy: 1511.5939344498888
energy_per_spring: 0.04158213948200618
max_force: 9.58327396549663e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.583e-07 < 1.0e-06."
wall_seconds: 6.75818199
timing:
  network_build_seconds: 0.005156303
  preprocessor_seconds: 0.014223893
  evaluation_seconds: 2.5210890930000014
  line_search_seconds: 0
  minimizer_other_seconds: 4.221970590999999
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
