seed: 8833769578218082471
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.2
realization: 3
lx: 256
ly: 192
vacancies: 9830
discarded_nodes: 3
nodes: 39319
free_nodes: 39115
springs: 94128
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28300
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 27557.934344018755
energy: 2370.0585715598936
energy_per_spring: 0.025179102621535502
max_force: 0.0826213151745209
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 8.262e-02."
wall_seconds: 31.340223374
timing:
  network_build_seconds: 0.004028587
  preprocessor_seconds: 0.001637297
  evaluation_seconds: 8.384611825000063
  line_search_seconds: 0
  minimizer_other_seconds: 22.95250172699994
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
