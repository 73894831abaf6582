seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 0
lx: 512
ly: 64
vacancies: 0
discarded_nodes: 0
nodes: 32768
free_nodes: 32256
springs: 97280
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28665
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 27848.926084265328
energy: 4027.6271734444363
energy_per_spring: 0.04140241749017718
max_force: 1.3117046326949211e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.312e-05."
wall_seconds: 34.411461031
timing:
  network_build_seconds: 0.012810487
  preprocessor_seconds: 0.040618586
  evaluation_seconds: 12.47670659400006
  line_search_seconds: 0
  minimizer_other_seconds: 21.892436507999943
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
