seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 2
lx: 256
ly: 80
vacancies: 0
discarded_nodes: 0
nodes: 20480
free_nodes: 20224
springs: 60928
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28057
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 17424.780269861716
energy: 2472.277217507994
energy_per_spring: 0.040577028911305046
max_force: 0.003495976351024596
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.496e-03."
wall_seconds: 26.106693643
timing:
  network_build_seconds: 0.001634943
  preprocessor_seconds: 0.001323676
  evaluation_seconds: 11.878213493000006
  line_search_seconds: 0
  minimizer_other_seconds: 14.226322361999996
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
