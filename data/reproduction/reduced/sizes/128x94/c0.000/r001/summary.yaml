seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 1
lx: 128
ly: 94
vacancies: 0
discarded_nodes: 0
nodes: 12032
free_nodes: 11904
springs: 35840
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27342
restarts: 0
evaluations: 29403
gradient_evaluations: 29403
initial_energy: 10200.369779197199
energy: 1472.940768223734
energy_per_spring: 0.04109767768481401
max_force: 9.811685670203102e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.812e-07 < 1.0e-06."
wall_seconds: 15.058862663
timing:
  network_build_seconds: 0.001308668
  preprocessor_seconds: 0.002162158
  evaluation_seconds: 7.153640285999994
  line_search_seconds: 0
  minimizer_other_seconds: 7.9025489540000065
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
