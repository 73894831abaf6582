seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 1
lx: 64
ly: 80
vacancies: 0
discarded_nodes: 0
nodes: 5120
free_nodes: 5056
springs: 15232
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 13592
restarts: 0
evaluations: 14235
gradient_evaluations: 14235
initial_energy: 4415.356441153438
energy: 663.0866448979734
energy_per_spring: 0.04353247406105393
max_force: 6.133551865850073e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 6.134e-07 < 1.0e-06."
wall_seconds: 2.535670259
timing:
  network_build_seconds: 0.000458564
  preprocessor_seconds: 0.00066261
  evaluation_seconds: 1.1958564390000008
  line_search_seconds: 0
  minimizer_other_seconds: 1.338930304999999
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
