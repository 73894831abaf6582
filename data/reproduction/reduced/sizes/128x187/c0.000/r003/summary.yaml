seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 3
lx: 128
ly: 187
vacancies: 0
discarded_nodes: 0
nodes: 23936
free_nodes: 23808
springs: 71552
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28615
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20315.784564079586
energy: 2886.7630755723503
energy_per_spring: 0.04034496695511447
max_force: 0.013015329082254043
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.302e-02."
wall_seconds: 22.882859584
timing:
  network_build_seconds: 0.001761742
  preprocessor_seconds: 0.001758426
  evaluation_seconds: 7.687814707000007
  line_search_seconds: 0
  minimizer_other_seconds: 15.192057612999992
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
