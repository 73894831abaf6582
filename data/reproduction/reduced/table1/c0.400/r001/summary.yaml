seed: 8405065564715707811
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.4
realization: 1
lx: 256
ly: 192
vacancies: 19661
discarded_nodes: 525
nodes: 28966
free_nodes: 28804
springs: 52550
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28578
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 14940.6394147093
energy: 776.5852366334118
energy_per_spring: 0.014778025435459786
max_force: 0.01307846698913806
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.308e-02."
wall_seconds: 24.795406121
timing:
  network_build_seconds: 0.004249553
  preprocessor_seconds: 0.001900695
  evaluation_seconds: 7.693079877000025
  line_search_seconds: 0
  minimizer_other_seconds: 17.099399663999975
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
