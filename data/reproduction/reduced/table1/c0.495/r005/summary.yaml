seed: 2190969374306610822
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.495
realization: 5
lx: 256
ly: 192
vacancies: 24330
discarded_nodes: 5597
nodes: 19225
free_nodes: 19101
springs: 30391
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 20187
restarts: 0
evaluations: 20939
gradient_evaluations: 20939
initial_energy: 8548.404241850962
energy: 383.0866805255182
energy_per_spring: 0.012605267366178086
max_force: 9.616447841642728e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.616e-07 < 1.0e-06."
wall_seconds: 12.090994009
timing:
  network_build_seconds: 0.004328843
  preprocessor_seconds: 0.000608277
  evaluation_seconds: 3.0817893749999983
  line_search_seconds: 0
  minimizer_other_seconds: 9.007991607000003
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
