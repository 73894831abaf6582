seed: 6818301642038490748
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.495
realization: 4
lx: 256
ly: 192
vacancies: 24330
discarded_nodes: 19039
nodes: 5783
free_nodes: 5649
springs: 9132
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28349
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 2727.2262126990236
energy: 127.96710415278656
energy_per_spring: 0.014013042504685344
max_force: 0.0001522711370663021
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.523e-04."
wall_seconds: 4.800672506
timing:
  network_build_seconds: 0.004160054
  preprocessor_seconds: 0.000367212
  evaluation_seconds: 1.622227225999999
  line_search_seconds: 0
  minimizer_other_seconds: 3.1778219860000014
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
