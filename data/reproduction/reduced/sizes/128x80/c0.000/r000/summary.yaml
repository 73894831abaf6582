seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 0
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
iterations: 20802
restarts: 0
evaluations: 21625
gradient_evaluations: 21625
initial_energy: 8747.498487120076
energy: 1236.7865596852275
energy_per_spring: 0.040598298308995126
max_force: 9.98048207523361e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.980e-07 < 1.0e-06."
wall_seconds: 9.956064252
timing:
  network_build_seconds: 0.00407288
  preprocessor_seconds: 0.012501203
  evaluation_seconds: 4.945666177999966
  line_search_seconds: 0
  minimizer_other_seconds: 4.997082554000034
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
