seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 3
lx: 512
ly: 96
vacancies: 0
discarded_nodes: 0
nodes: 49152
free_nodes: 48640
springs: 146432
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28734
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 41434.14338715115
energy: 5917.300649586887
energy_per_spring: 0.040409887521763596
max_force: 0.02254206814159084
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.254e-02."
wall_seconds: 54.733523905
timing:
  network_build_seconds: 0.003428254
  preprocessor_seconds: 0.003537271
  evaluation_seconds: 20.370318369000092
  line_search_seconds: 0
  minimizer_other_seconds: 34.35726805899991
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
