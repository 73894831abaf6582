seed: 2763152294744512206
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.1
realization: 1
lx: 256
ly: 192
vacancies: 4915
discarded_nodes: 0
nodes: 44237
free_nodes: 44004
springs: 119038
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28740
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 34025.469842449886
energy: 3875.8377680753956
energy_per_spring: 0.03255966807301362
max_force: 0.10734286670198245
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.073e-01."
wall_seconds: 44.353278298
timing:
  network_build_seconds: 0.004914608
  preprocessor_seconds: 0.001971988
  evaluation_seconds: 16.967058720000043
  line_search_seconds: 0
  minimizer_other_seconds: 27.382277914999957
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
