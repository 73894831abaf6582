seed: 8568232097000405199
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.1
realization: 8
lx: 256
ly: 192
vacancies: 4915
discarded_nodes: 0
nodes: 44237
free_nodes: 44010
springs: 118976
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28516
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 33950.55215463431
energy: 3821.8299707752467
energy_per_spring: 0.03212269676888824
max_force: 0.2769947842210371
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.770e-01."
wall_seconds: 36.25524437
timing:
  network_build_seconds: 0.00358496
  preprocessor_seconds: 0.001800404
  evaluation_seconds: 10.296062059999995
  line_search_seconds: 0
  minimizer_other_seconds: 25.955728136000005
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
