seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 1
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
iterations: 15083
restarts: 0
evaluations: 16149
gradient_evaluations: 16149
initial_energy: 10342.82086783856
energy: 1542.1657923229604
energy_per_spring: 0.04242313469198285
max_force: 9.522639859982363e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.523e-07 < 1.0e-06."
wall_seconds: 6.785511155
timing:
  network_build_seconds: 0.0013208
  preprocessor_seconds: 0.002702075
  evaluation_seconds: 3.003906183999986
  line_search_seconds: 0
  minimizer_other_seconds: 3.778499165000014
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
