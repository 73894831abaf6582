seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 1
lx: 128
ly: 48
vacancies: 0
discarded_nodes: 0
nodes: 6144
free_nodes: 6016
springs: 18176
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 7877
restarts: 0
evaluations: 8293
gradient_evaluations: 8293
initial_energy: 5231.995475349981
energy: 792.9554120900332
energy_per_spring: 0.04362650814755904
max_force: 8.303159992895104e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 8.303e-07 < 1.0e-06."
wall_seconds: 1.792653613
timing:
  network_build_seconds: 0.000608027
  preprocessor_seconds: 0.001185536
  evaluation_seconds: 0.8190518029999999
  line_search_seconds: 0
  minimizer_other_seconds: 0.972162635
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
