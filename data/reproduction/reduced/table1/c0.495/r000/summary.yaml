seed: 15913563236631206784
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.495
realization: 0
lx: 256
ly: 192
vacancies: 24330
discarded_nodes: 12204
nodes: 12618
free_nodes: 12488
springs: 20059
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28672
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 5573.373110575761
energy: 257.04423162808285
energy_per_spring: 0.012814409074633973
max_force: 3.8804206533404884e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.880e-05."
wall_seconds: 11.130710469
timing:
  network_build_seconds: 0.004388716
  preprocessor_seconds: 0.000698186
  evaluation_seconds: 3.4722850650000194
  line_search_seconds: 0
  minimizer_other_seconds: 7.657231462999981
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
