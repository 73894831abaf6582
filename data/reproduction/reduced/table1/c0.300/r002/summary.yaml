seed: 8031668958793183518
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.3
realization: 2
lx: 256
ly: 192
vacancies: 14746
discarded_nodes: 42
nodes: 34364
free_nodes: 34184
springs: 71982
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28003
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20812.33404853216
energy: 1361.5080322168762
energy_per_spring: 0.018914562421395296
max_force: 0.05361376646290089
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 5.361e-02."
wall_seconds: 31.107510766
timing:
  network_build_seconds: 0.004040589
  preprocessor_seconds: 0.002060977
  evaluation_seconds: 10.065570792999974
  line_search_seconds: 0
  minimizer_other_seconds: 21.038642295000027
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
