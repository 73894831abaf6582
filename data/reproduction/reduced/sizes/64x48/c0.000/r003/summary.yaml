seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 3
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
iterations: 5039
restarts: 0
evaluations: 5255
gradient_evaluations: 5255
initial_energy: 2533.0377362224413
energy: 354.75056518774795
energy_per_spring: 0.03903505338773635
max_force: 6.412079392864589e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 6.412e-07 < 1.0e-06."
wall_seconds: 0.574250993
timing:
  network_build_seconds: 0.000284366
  preprocessor_seconds: 0.000497739
  evaluation_seconds: 0.281335992
  line_search_seconds: 0
  minimizer_other_seconds: 0.29219926200000007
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
