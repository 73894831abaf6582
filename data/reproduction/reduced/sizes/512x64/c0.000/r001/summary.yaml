seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 1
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
iterations: 28447
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 27742.968448928936
energy: 4010.2684365200585
energy_per_spring: 0.041223976526727574
max_force: 0.022345803223467575
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.235e-02."
wall_seconds: 43.33619484
timing:
  network_build_seconds: 0.002674674
  preprocessor_seconds: 0.005046095
  evaluation_seconds: 19.265119424000265
  line_search_seconds: 0
  minimizer_other_seconds: 24.063927986999733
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
