seed: 13601287285519389808
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.2
realization: 0
lx: 256
ly: 192
vacancies: 9830
discarded_nodes: 2
nodes: 39320
free_nodes: 39116
springs: 94008
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28648
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 26731.278943697464
energy: 2334.1093760235526
energy_per_spring: 0.024828837716189607
max_force: 0.393700410546274
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.937e-01."
wall_seconds: 30.920728076
timing:
  network_build_seconds: 0.004267086
  preprocessor_seconds: 0.001510749
  evaluation_seconds: 8.252720296000085
  line_search_seconds: 0
  minimizer_other_seconds: 22.665107951999914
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
