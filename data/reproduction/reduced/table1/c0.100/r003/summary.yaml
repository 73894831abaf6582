seed: 18334526763181795752
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.1
realization: 3
lx: 256
ly: 192
vacancies: 4915
discarded_nodes: 0
nodes: 44237
free_nodes: 43996
springs: 119028
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28466
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 33964.85227083625
energy: 3871.9175075129874
energy_per_spring: 0.03252946791942222
max_force: 0.11619755794046965
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.162e-01."
wall_seconds: 43.293279183
timing:
  network_build_seconds: 0.00368593
  preprocessor_seconds: 0.00164928
  evaluation_seconds: 16.89825015000016
  line_search_seconds: 0
  minimizer_other_seconds: 26.391005474999844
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
