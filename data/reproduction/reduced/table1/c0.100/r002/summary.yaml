seed: 2722516887026992219
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.1
realization: 2
lx: 256
ly: 192
vacancies: 4915
discarded_nodes: 0
nodes: 44237
free_nodes: 44002
springs: 119069
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 29035
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 33915.971082264194
energy: 3901.470654767606
energy_per_spring: 0.032766468642279736
max_force: 0.02883493674504614
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.883e-02."
wall_seconds: 45.07318179
timing:
  network_build_seconds: 0.003725415
  preprocessor_seconds: 0.001504867
  evaluation_seconds: 16.25423605300001
  line_search_seconds: 0
  minimizer_other_seconds: 28.81560482699999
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
