seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 3
lx: 256
ly: 94
vacancies: 0
discarded_nodes: 0
nodes: 24064
free_nodes: 23808
springs: 71680
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28508
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20344.25234882621
energy: 2901.644753036648
energy_per_spring: 0.040480535059105024
max_force: 0.0018449741388392032
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.845e-03."
wall_seconds: 26.736447099
timing:
  network_build_seconds: 0.001768054
  preprocessor_seconds: 0.001107889
  evaluation_seconds: 11.444542203999925
  line_search_seconds: 0
  minimizer_other_seconds: 15.289701208000077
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
