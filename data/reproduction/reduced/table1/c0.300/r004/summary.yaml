seed: 17498278056614468623
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.3
realization: 4
lx: 256
ly: 192
vacancies: 14746
discarded_nodes: 44
nodes: 34362
free_nodes: 34192
springs: 72019
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28374
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20243.049327818484
energy: 1339.6080640183204
energy_per_spring: 0.018600759022179152
max_force: 0.061345591296450425
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 6.135e-02."
wall_seconds: 31.508394728
timing:
  network_build_seconds: 0.003880878
  preprocessor_seconds: 0.001190816
  evaluation_seconds: 10.302418143999885
  line_search_seconds: 0
  minimizer_other_seconds: 21.203443679000117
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
