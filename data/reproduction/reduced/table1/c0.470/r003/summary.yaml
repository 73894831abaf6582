seed: 10672253052804001446
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.47
realization: 3
lx: 256
ly: 192
vacancies: 23101
discarded_nodes: 2066
nodes: 23985
free_nodes: 23850
springs: 39288
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27209
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 11972.440568914102
energy: 535.5287585318656
energy_per_spring: 0.013630848058742252
max_force: 0.018208618347068356
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.821e-02."
wall_seconds: 17.791207072
timing:
  network_build_seconds: 0.004261946
  preprocessor_seconds: 0.000735196
  evaluation_seconds: 4.835006767999996
  line_search_seconds: 0
  minimizer_other_seconds: 12.954660401000005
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
