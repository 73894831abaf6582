seed: 9844304322360578333
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.47
realization: 5
lx: 256
ly: 192
vacancies: 23101
discarded_nodes: 2068
nodes: 23983
free_nodes: 23847
springs: 39251
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28389
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 10983.963064660455
energy: 507.0934138901627
energy_per_spring: 0.012919248271130996
max_force: 0.00022931165595568848
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.293e-04."
wall_seconds: 18.915059557
timing:
  network_build_seconds: 0.004320919
  preprocessor_seconds: 0.001115694
  evaluation_seconds: 5.612357274000043
  line_search_seconds: 0
  minimizer_other_seconds: 13.300822648999958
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
