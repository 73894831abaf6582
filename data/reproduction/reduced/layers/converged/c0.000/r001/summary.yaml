seed: 483497981819770332
experiment_seed: 2004
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0
realization: 1
lx: 256
ly: 768
vacancies: 0
discarded_nodes: 0
nodes: 196608
free_nodes: 196352
springs: 589312
minimizer: preconditioned_lbfgs
threads: 1
lbfgs_rank: 20
iterations: 960
restarts: 0
evaluations: 1000
gradient_evaluations: 1000
initial_energy: 169483.74398699007
energy: 23551.51256125336
energy_per_spring: 0.03996442047888616
max_force: 9.341945238355853e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY. [0 warm-up iterations, cholesky_clipped preconditioner: 3 factorisations (0 of the full Hessian), nnz(L) 36645372, factorisation 9.62 s, triangular solves 31.16 s]"
wall_seconds: 56.056806998
timing:
  network_build_seconds: 0.019865491
  preprocessor_seconds: 0
  evaluation_seconds: 36.2339768409729
  line_search_seconds: 0.05778241157531738
  minimizer_other_seconds: 9.962085962295532
  postprocessor_seconds: 0
preconditioner:
  warmup_iterations: 0
  factorizations: 3
  full_factorizations: 0
  factor_nonzeros: 36645372
  factorization_seconds: 9.622993337
  solve_seconds: 31.160902130999975
  floppy_nodes: -1
  rigidity_seconds: 0
  refreshes:
    - {iteration: 437, energy_before: 23555.400233558823, energy_after: 23555.400233558823, max_force: 0.008040255436266311}
    - {iteration: 927, energy_before: 23551.512561753043, energy_after: 23551.512561753043, max_force: 8.158899408294493e-05}
