seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 3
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
iterations: 28631
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 27600.344162531244
energy: 3996.458106694173
energy_per_spring: 0.041082011787563454
max_force: 2.710031733248186e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.710e-05."
wall_seconds: 41.562248715
timing:
  network_build_seconds: 0.00237576
  preprocessor_seconds: 0.00253495
  evaluation_seconds: 17.91046778400016
  line_search_seconds: 0
  minimizer_other_seconds: 23.64780453199984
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
