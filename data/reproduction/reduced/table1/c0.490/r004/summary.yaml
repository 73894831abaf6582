seed: 14488640246243417076
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.49
realization: 4
lx: 256
ly: 192
vacancies: 24084
discarded_nodes: 3982
nodes: 21086
free_nodes: 20960
springs: 33443
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28882
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 9279.690564870038
energy: 398.633295325176
energy_per_spring: 0.011919782774427413
max_force: 1.5083022539941204e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.508e-05."
wall_seconds: 16.615096293
timing:
  network_build_seconds: 0.004537316
  preprocessor_seconds: 0.000775222
  evaluation_seconds: 4.855817231000029
  line_search_seconds: 0
  minimizer_other_seconds: 11.757856819999972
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
