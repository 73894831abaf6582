seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 2
lx: 128
ly: 80
vacancies: 0
discarded_nodes: 0
nodes: 10240
free_nodes: 10112
springs: 30464
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28180
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 8953.412328723774
energy: 1265.4557694717264
energy_per_spring: 0.04153938318906665
max_force: 1.6622662363796614e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.662e-05."
wall_seconds: 12.397581086
timing:
  network_build_seconds: 0.001043107
  preprocessor_seconds: 0.000857086
  evaluation_seconds: 5.737390448000008
  line_search_seconds: 0
  minimizer_other_seconds: 6.658811104999991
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
