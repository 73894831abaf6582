seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 0
lx: 256
ly: 80
vacancies: 0
discarded_nodes: 0
nodes: 20480
free_nodes: 20224
springs: 60928
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28593
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 17317.703748251868
energy: 2490.089644174873
energy_per_spring: 0.04086938097713486
max_force: 0.0001118704930893194
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.119e-04."
wall_seconds: 25.537102487
timing:
  network_build_seconds: 0.00879271
  preprocessor_seconds: 0.026676063
  evaluation_seconds: 9.90360040199998
  line_search_seconds: 0
  minimizer_other_seconds: 15.605374715000018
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
