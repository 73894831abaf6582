seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 2
lx: 64
ly: 80
vacancies: 0
discarded_nodes: 0
nodes: 5120
free_nodes: 5056
springs: 15232
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 14206
restarts: 0
evaluations: 14956
gradient_evaluations: 14956
initial_energy: 4416.33586793383
energy: 619.900399133453
energy_per_spring: 0.04069724259016892
max_force: 7.959949733793437e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 7.960e-07 < 1.0e-06."
wall_seconds: 2.677264415
timing:
  network_build_seconds: 0.000373875
  preprocessor_seconds: 0.000281582
  evaluation_seconds: 1.259997502999996
  line_search_seconds: 0
  minimizer_other_seconds: 1.416739939000004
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
