seed: 5756118827518521142
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.3
realization: 8
lx: 256
ly: 192
vacancies: 14746
discarded_nodes: 49
nodes: 34357
free_nodes: 34171
springs: 71936
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28115
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20737.425592609754
energy: 1389.9723088521184
energy_per_spring: 0.019322346375279673
max_force: 0.29642311103211394
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.964e-01."
wall_seconds: 29.951720706
timing:
  network_build_seconds: 0.004009391
  preprocessor_seconds: 0.001250247
  evaluation_seconds: 9.877803018000058
  line_search_seconds: 0
  minimizer_other_seconds: 20.07139720499994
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
