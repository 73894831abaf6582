seed: 11314489130817381638
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.495
realization: 1
lx: 256
ly: 192
vacancies: 24330
discarded_nodes: 4881
nodes: 19941
free_nodes: 19813
springs: 31396
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28694
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 8922.035168433484
energy: 397.3440138074481
energy_per_spring: 0.012655880169685569
max_force: 0.0010212716550940526
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.021e-03."
wall_seconds: 20.167377991
timing:
  network_build_seconds: 0.004316409
  preprocessor_seconds: 0.000783027
  evaluation_seconds: 6.231655714999965
  line_search_seconds: 0
  minimizer_other_seconds: 13.933990000000035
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
