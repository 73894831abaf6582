seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 2
lx: 512
ly: 187
vacancies: 0
discarded_nodes: 0
nodes: 95744
free_nodes: 95232
springs: 286208
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28863
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 82223.63456751908
energy: 11714.888837593986
energy_per_spring: 0.040931381504339455
max_force: 1.1940260446492257
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.194e+00."
wall_seconds: 162.721625765
timing:
  network_build_seconds: 0.00960361
  preprocessor_seconds: 0.0093494
  evaluation_seconds: 57.92845999400019
  line_search_seconds: 0
  minimizer_other_seconds: 104.7730478439998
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
