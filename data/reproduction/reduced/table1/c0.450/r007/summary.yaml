seed: 13983614581587338207
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.45
realization: 7
lx: 256
ly: 192
vacancies: 22118
discarded_nodes: 1126
nodes: 25908
free_nodes: 25753
springs: 43671
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28732
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 12123.655237888954
energy: 597.7951665081538
energy_per_spring: 0.013688607233820012
max_force: 0.00215436764758034
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.154e-03."
wall_seconds: 25.40338742
timing:
  network_build_seconds: 0.005697183
  preprocessor_seconds: 0.001762174
  evaluation_seconds: 7.292720518000007
  line_search_seconds: 0
  minimizer_other_seconds: 18.107721015999992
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
