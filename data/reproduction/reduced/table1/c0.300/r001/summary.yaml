seed: 4322583793960813393
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.3
realization: 1
lx: 256
ly: 192
vacancies: 14746
discarded_nodes: 54
nodes: 34352
free_nodes: 34174
springs: 71863
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27859
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20093.733670028156
energy: 1379.7943080156465
energy_per_spring: 0.019200343821099124
max_force: 0.03087402728908379
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.087e-02."
wall_seconds: 29.305400531
timing:
  network_build_seconds: 0.004042773
  preprocessor_seconds: 0.001066582
  evaluation_seconds: 9.176144608999993
  line_search_seconds: 0
  minimizer_other_seconds: 20.12692422500001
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
