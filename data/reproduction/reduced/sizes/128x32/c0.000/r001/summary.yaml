seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 1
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
iterations: 7606
restarts: 0
evaluations: 8053
gradient_evaluations: 8053
initial_energy: 3507.092554580553
energy: 542.984872602655
energy_per_spring: 0.04512839699157704
max_force: 9.824637705602157e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.825e-07 < 1.0e-06."
wall_seconds: 1.579183329
timing:
  network_build_seconds: 0.000404534
  preprocessor_seconds: 0.000732812
  evaluation_seconds: 0.8347490339999983
  line_search_seconds: 0
  minimizer_other_seconds: 0.7434245410000018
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
