seed: 9122158650438653794
experiment_seed: 2002
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 0
lx: 1024
ly: 768
vacancies: 0
discarded_nodes: 0
nodes: 786432
free_nodes: 785408
springs: 2357248
minimizer: preconditioned_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 1130
restarts: 0
evaluations: 1173
gradient_evaluations: 1173
initial_energy: 671494.2481276977
energy: 93980.4999360852
energy_per_spring: 0.039868736737112595
max_force: 9.033412027847909e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY. [0 warm-up iterations, cholesky_clipped preconditioner: 3 factorisations (0 of the full Hessian), nnz(L) 171744188, factorisation 133.94 s, triangular solves 134.34 s]"
wall_seconds: 344.224220891
timing:
  network_build_seconds: 0.373125268
  preprocessor_seconds: 0
  evaluation_seconds: 155.46497082710266
  line_search_seconds: 0.6616711616516113
  minimizer_other_seconds: 52.1234028339386
  postprocessor_seconds: 0
preconditioner:
  warmup_iterations: 0
  factorizations: 3
  full_factorizations: 0
  factor_nonzeros: 171744188
  factorization_seconds: 133.938070654
  solve_seconds: 134.33619202099985
  floppy_nodes: -1
  rigidity_seconds: 0
  refreshes:
    - {iteration: 794, energy_before: 93982.70306680501, energy_after: 93982.70306680501, max_force: 0.009825352908046814}
    - {iteration: 929, energy_before: 93981.47834993135, energy_after: 93981.47834993135, max_force: 9.797495023401714e-05}
