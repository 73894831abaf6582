seed: 12675785859137556384
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0
realization: 3
lx: 256
ly: 192
vacancies: 0
discarded_nodes: 0
nodes: 49152
free_nodes: 48896
springs: 146944
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28841
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 41402.654362039684
energy: 5887.732205490036
energy_per_spring: 0.04006786398553215
max_force: 0.14043176186360157
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.404e-01."
wall_seconds: 50.393166011
timing:
  network_build_seconds: 0.003520749
  preprocessor_seconds: 0.003352381
  evaluation_seconds: 17.414856753999967
  line_search_seconds: 0
  minimizer_other_seconds: 32.972297620000035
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
