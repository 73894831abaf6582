seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 2
lx: 256
ly: 64
vacancies: 0
discarded_nodes: 0
nodes: 16384
free_nodes: 16128
springs: 48640
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28124
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 14018.766125737107
energy: 1993.3662008889153
energy_per_spring: 0.0409820353801175
max_force: 1.8034916629494635e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.803e-05."
wall_seconds: 16.933726901
timing:
  network_build_seconds: 0.001235801
  preprocessor_seconds: 0.001450024
  evaluation_seconds: 7.3714634049999965
  line_search_seconds: 0
  minimizer_other_seconds: 9.559981863000004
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
