seed: 16213897030497564691
experiment_seed: 2004
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0
realization: 0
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
iterations: 778
restarts: 0
evaluations: 792
gradient_evaluations: 792
initial_energy: 168104.40844837914
energy: 23568.422286439818
energy_per_spring: 0.039993114490184854
max_force: 9.193645879382317e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "USER_SUCCESS: User callback returned SOLVER_TERMINATE_SUCCESSFULLY. [0 warm-up iterations, cholesky_clipped preconditioner: 3 factorisations (0 of the full Hessian), nnz(L) 36645372, factorisation 12.45 s, triangular solves 22.70 s]"
wall_seconds: 46.95504154
timing:
  network_build_seconds: 0.057816375
  preprocessor_seconds: 0
  evaluation_seconds: 26.316830158233643
  line_search_seconds: 0.05071520805358887
  minimizer_other_seconds: 7.671398401260376
  postprocessor_seconds: 0
preconditioner:
  warmup_iterations: 0
  factorizations: 3
  full_factorizations: 0
  factor_nonzeros: 36645372
  factorization_seconds: 12.450223133
  solve_seconds: 22.701358384000013
  floppy_nodes: -1
  rigidity_seconds: 0
  refreshes:
    - {iteration: 360, energy_before: 23572.629823618776, energy_after: 23572.629823618776, max_force: 0.009926761410369411}
    - {iteration: 755, energy_before: 23568.422286639772, energy_after: 23568.422286639772, max_force: 9.676253405591084e-05}
