seed: 9839256276910276588
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.1
realization: 6
lx: 256
ly: 192
vacancies: 4915
discarded_nodes: 0
nodes: 44237
free_nodes: 44009
springs: 119015
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28545
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 34017.52678187525
energy: 3873.442876690253
energy_per_spring: 0.03254583772373443
max_force: 0.11363198108543396
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.136e-01."
wall_seconds: 44.185798869
timing:
  network_build_seconds: 0.00359481
  preprocessor_seconds: 0.001503716
  evaluation_seconds: 14.63418647599989
  line_search_seconds: 0
  minimizer_other_seconds: 29.54747263800011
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
