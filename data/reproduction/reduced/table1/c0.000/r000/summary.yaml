seed: 9122158650438653794
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0
realization: 0
lx: 256
ly: 192
vacancies: 0
discarded_nodes: 0
nodes: 49152
free_nodes: 48896
springs: 146944
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28708
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 41588.34874602007
energy: 5930.138185580894
energy_per_spring: 0.04035644997809298
max_force: 0.29458877492838764
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.946e-01."
wall_seconds: 40.110315543
timing:
  network_build_seconds: 0.013598874
  preprocessor_seconds: 0.042203133
  evaluation_seconds: 11.883710163999966
  line_search_seconds: 0
  minimizer_other_seconds: 28.182117497000036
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
