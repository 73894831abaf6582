seed: 7247644476852323168
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.4
realization: 7
lx: 256
ly: 192
vacancies: 19661
discarded_nodes: 390
nodes: 29101
free_nodes: 28946
springs: 52571
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27740
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 14637.264979935722
energy: 767.115704656303
energy_per_spring: 0.014591993773302829
max_force: 0.012934241435413541
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.293e-02."
wall_seconds: 32.513888663
timing:
  network_build_seconds: 0.005663791
  preprocessor_seconds: 0.002357817
  evaluation_seconds: 12.109426758000046
  line_search_seconds: 0
  minimizer_other_seconds: 20.400667399999953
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
