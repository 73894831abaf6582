seed: 16154984605456548976
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.47
realization: 0
lx: 256
ly: 192
vacancies: 23101
discarded_nodes: 1896
nodes: 24155
free_nodes: 24022
springs: 39467
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28663
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 10987.026105456489
energy: 514.9713041955662
energy_per_spring: 0.013048149192884339
max_force: 6.661365679450082e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 6.661e-05."
wall_seconds: 18.626632357
timing:
  network_build_seconds: 0.004753715
  preprocessor_seconds: 0.001016507
  evaluation_seconds: 4.491208610000001
  line_search_seconds: 0
  minimizer_other_seconds: 14.133583525999999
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
