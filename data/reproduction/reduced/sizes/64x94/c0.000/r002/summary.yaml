seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 2
lx: 64
ly: 94
vacancies: 0
discarded_nodes: 0
nodes: 6016
free_nodes: 5952
springs: 17920
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27814
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 5355.587505764953
energy: 730.2910400026738
energy_per_spring: 0.04075284821443492
max_force: 0.0015510104146993497
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.551e-03."
wall_seconds: 6.366645804
timing:
  network_build_seconds: 0.000543665
  preprocessor_seconds: 0.000660375
  evaluation_seconds: 2.9761870549999845
  line_search_seconds: 0
  minimizer_other_seconds: 3.389562680000015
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
