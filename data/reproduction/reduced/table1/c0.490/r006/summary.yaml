seed: 17305450981301997104
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.49
realization: 6
lx: 256
ly: 192
vacancies: 24084
discarded_nodes: 4783
nodes: 20285
free_nodes: 20164
springs: 32216
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28133
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 9311.483484270717
energy: 411.0829255892003
energy_per_spring: 0.012760210007114485
max_force: 0.0001665304389582012
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.665e-04."
wall_seconds: 16.356490998
timing:
  network_build_seconds: 0.004196703
  preprocessor_seconds: 0.000686815
  evaluation_seconds: 4.860049231999987
  line_search_seconds: 0
  minimizer_other_seconds: 11.494978276000012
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
