seed: 6049947469057808472
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.49
realization: 1
lx: 256
ly: 192
vacancies: 24084
discarded_nodes: 4850
nodes: 20218
free_nodes: 20094
springs: 31985
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28177
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 9119.550488024508
energy: 406.3430210217959
energy_per_spring: 0.01270417448872271
max_force: 3.57411571576538e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.574e-05."
wall_seconds: 16.541540187
timing:
  network_build_seconds: 0.004246758
  preprocessor_seconds: 0.00062043
  evaluation_seconds: 5.2026687819999555
  line_search_seconds: 0
  minimizer_other_seconds: 11.337612913000045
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
