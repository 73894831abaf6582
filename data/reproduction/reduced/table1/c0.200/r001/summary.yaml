seed: 5892747959216684357
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.2
realization: 1
lx: 256
ly: 192
vacancies: 9830
discarded_nodes: 2
nodes: 39320
free_nodes: 39109
springs: 93945
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28962
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 26732.703092524673
energy: 2317.712681117762
energy_per_spring: 0.024670953016315524
max_force: 0.10506975121814549
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.051e-01."
wall_seconds: 31.761168267
timing:
  network_build_seconds: 0.003927075
  preprocessor_seconds: 0.001551657
  evaluation_seconds: 8.575276486000034
  line_search_seconds: 0
  minimizer_other_seconds: 23.18281468699997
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
