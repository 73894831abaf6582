seed: 9515696715279027345
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.49
realization: 5
lx: 256
ly: 192
vacancies: 24084
discarded_nodes: 6537
nodes: 18531
free_nodes: 18397
springs: 29372
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28794
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 8178.676553734667
energy: 375.4823367469216
energy_per_spring: 0.012783682988796187
max_force: 0.00028405279317557895
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.841e-04."
wall_seconds: 14.360605048
timing:
  network_build_seconds: 0.004214989
  preprocessor_seconds: 0.000584202
  evaluation_seconds: 4.291963715000009
  line_search_seconds: 0
  minimizer_other_seconds: 10.06757283699999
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
