seed: 15315062758706175347
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.495
realization: 3
lx: 256
ly: 192
vacancies: 24330
discarded_nodes: 4001
nodes: 20821
free_nodes: 20683
springs: 32918
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28146
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 9329.273076048563
energy: 427.36514204731765
energy_per_spring: 0.01298271893940451
max_force: 2.5557279647148157e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.556e-05."
wall_seconds: 17.139166169
timing:
  network_build_seconds: 0.004441646
  preprocessor_seconds: 0.000865002
  evaluation_seconds: 5.131169350999985
  line_search_seconds: 0
  minimizer_other_seconds: 12.006431567000014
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
