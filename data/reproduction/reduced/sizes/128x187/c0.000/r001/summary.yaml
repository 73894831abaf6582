seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 1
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
iterations: 28740
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20195.076166411003
energy: 2859.245768945532
energy_per_spring: 0.03996038921267794
max_force: 0.07001980009131853
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 7.002e-02."
wall_seconds: 28.885891818
timing:
  network_build_seconds: 0.002714319
  preprocessor_seconds: 0.002490536
  evaluation_seconds: 12.338510323999957
  line_search_seconds: 0
  minimizer_other_seconds: 16.54319952700004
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
