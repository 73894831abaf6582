seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 1
lx: 64
ly: 64
vacancies: 0
discarded_nodes: 0
nodes: 4096
free_nodes: 4032
springs: 12160
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 10247
restarts: 0
evaluations: 10737
gradient_evaluations: 10737
initial_energy: 3538.9546693825628
energy: 542.6630947283692
energy_per_spring: 0.04462689923753036
max_force: 9.866273821268479e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.866e-07 < 1.0e-06."
wall_seconds: 1.564774107
timing:
  network_build_seconds: 0.000332226
  preprocessor_seconds: 0.000735788
  evaluation_seconds: 0.751632547000004
  line_search_seconds: 0
  minimizer_other_seconds: 0.8121744369999959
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
