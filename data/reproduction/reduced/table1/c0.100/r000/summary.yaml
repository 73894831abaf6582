seed: 3414740163768528780
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.1
realization: 0
lx: 256
ly: 192
vacancies: 4915
discarded_nodes: 0
nodes: 44237
free_nodes: 44003
springs: 119035
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28172
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 33840.782895226956
energy: 3838.929181732534
energy_per_spring: 0.03225042367146246
max_force: 0.2563683730828066
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.564e-01."
wall_seconds: 48.434768392
timing:
  network_build_seconds: 0.004119879
  preprocessor_seconds: 0.002837942
  evaluation_seconds: 20.233668528000027
  line_search_seconds: 0
  minimizer_other_seconds: 28.195699590999975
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
