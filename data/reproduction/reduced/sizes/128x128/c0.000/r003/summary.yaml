seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 3
lx: 128
ly: 128
vacancies: 0
discarded_nodes: 0
nodes: 16384
free_nodes: 16256
springs: 48896
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28855
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 13629.605735529893
energy: 1957.962243556664
energy_per_spring: 0.04004340321410062
max_force: 1.5131816400776668e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.513e-05."
wall_seconds: 15.031221429
timing:
  network_build_seconds: 0.001255598
  preprocessor_seconds: 0.000853859
  evaluation_seconds: 5.2338239639999955
  line_search_seconds: 0
  minimizer_other_seconds: 9.795893658000004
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
