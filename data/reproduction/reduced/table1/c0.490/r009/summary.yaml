seed: 3311611870285032802
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.49
realization: 9
lx: 256
ly: 192
vacancies: 24084
discarded_nodes: 4963
nodes: 20105
free_nodes: 19970
springs: 32133
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28201
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 9297.016225015212
energy: 415.1016612333199
energy_per_spring: 0.012918235497255777
max_force: 0.00013502005475918297
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.350e-04."
wall_seconds: 17.646969232
timing:
  network_build_seconds: 0.005298081
  preprocessor_seconds: 0.000883496
  evaluation_seconds: 4.922858634000022
  line_search_seconds: 0
  minimizer_other_seconds: 12.722564721999976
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
