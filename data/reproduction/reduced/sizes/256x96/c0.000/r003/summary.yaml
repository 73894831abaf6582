seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 3
lx: 256
ly: 96
vacancies: 0
discarded_nodes: 0
nodes: 24576
free_nodes: 24320
springs: 73216
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28558
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20761.37204222862
energy: 2961.8710897843384
energy_per_spring: 0.04045387742821704
max_force: 0.02956891179913375
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.957e-02."
wall_seconds: 40.669839715
timing:
  network_build_seconds: 0.001690127
  preprocessor_seconds: 0.001672193
  evaluation_seconds: 22.151777957000064
  line_search_seconds: 0
  minimizer_other_seconds: 18.509914034999937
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
