seed: 7992187091714223457
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.45
realization: 6
lx: 256
ly: 192
vacancies: 22118
discarded_nodes: 1176
nodes: 25858
free_nodes: 25706
springs: 43416
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28331
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 12203.76919508806
energy: 584.6530424745617
energy_per_spring: 0.01346630372384747
max_force: 0.0006386562747940916
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 6.387e-04."
wall_seconds: 23.784840363
timing:
  network_build_seconds: 0.00539873
  preprocessor_seconds: 0.001057685
  evaluation_seconds: 6.886134399000047
  line_search_seconds: 0
  minimizer_other_seconds: 16.89647871299995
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
