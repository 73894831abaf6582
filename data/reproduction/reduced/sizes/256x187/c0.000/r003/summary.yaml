seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 3
lx: 256
ly: 187
vacancies: 0
discarded_nodes: 0
nodes: 47872
free_nodes: 47616
springs: 143104
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28759
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 40452.75823165593
energy: 5788.2930051194335
energy_per_spring: 0.04044815662119461
max_force: 0.39026730207380433
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.903e-01."
wall_seconds: 95.686047221
timing:
  network_build_seconds: 0.003376757
  preprocessor_seconds: 0.002856887
  evaluation_seconds: 53.3608518999998
  line_search_seconds: 0
  minimizer_other_seconds: 42.3190377800002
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
