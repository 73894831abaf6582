seed: 2127501504209119151
experiment_seed: 2002
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 5
lx: 512
ly: 384
vacancies: 0
discarded_nodes: 0
nodes: 196608
free_nodes: 196096
springs: 588800
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27905
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 168296.6477951884
energy: 24426.500550193457
energy_per_spring: 0.04148522511921443
max_force: 3.342657075705439
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.343e+00."
wall_seconds: 272.280365108
timing:
  network_build_seconds: 0.015576662
  preprocessor_seconds: 0.018032533
  evaluation_seconds: 73.727079996
  line_search_seconds: 0
  minimizer_other_seconds: 198.50745219500004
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
