seed: 12675785859137556384
experiment_seed: 2002
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 3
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
iterations: 28656
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 167148.67149812682
energy: 24346.80129713655
energy_per_spring: 0.04134986633345202
max_force: 0.4871248840532595
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.871e-01."
wall_seconds: 302.953446786
timing:
  network_build_seconds: 0.020541275
  preprocessor_seconds: 0.036382247
  evaluation_seconds: 97.81529624700038
  line_search_seconds: 0
  minimizer_other_seconds: 205.0679681139996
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
