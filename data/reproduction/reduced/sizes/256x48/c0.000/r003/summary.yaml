seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 3
lx: 256
ly: 48
vacancies: 0
discarded_nodes: 0
nodes: 12288
free_nodes: 12032
springs: 36352
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 9529
restarts: 0
evaluations: 9875
gradient_evaluations: 9875
initial_energy: 10205.857168590146
energy: 1494.1840168592303
energy_per_spring: 0.041103213491946254
max_force: 5.655347405097988e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 5.655e-07 < 1.0e-06."
wall_seconds: 4.386865765
timing:
  network_build_seconds: 0.001128708
  preprocessor_seconds: 0.000656759
  evaluation_seconds: 1.6424811489999915
  line_search_seconds: 0
  minimizer_other_seconds: 2.743116384000009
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
