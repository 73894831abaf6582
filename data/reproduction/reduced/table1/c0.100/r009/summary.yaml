seed: 12229425020870499905
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.1
realization: 9
lx: 256
ly: 192
vacancies: 4915
discarded_nodes: 0
nodes: 44237
free_nodes: 44004
springs: 119001
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28764
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 34083.170658318355
energy: 3917.5220119991777
energy_per_spring: 0.0329200764027124
max_force: 0.15427227186594172
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.543e-01."
wall_seconds: 34.807768695
timing:
  network_build_seconds: 0.003500552
  preprocessor_seconds: 0.001754759
  evaluation_seconds: 9.708140494999997
  line_search_seconds: 0
  minimizer_other_seconds: 25.096087844000003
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
