seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 1
lx: 256
ly: 80
vacancies: 0
discarded_nodes: 0
nodes: 20480
free_nodes: 20224
springs: 60928
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27716
restarts: 0
evaluations: 29319
gradient_evaluations: 29319
initial_energy: 17110.91252833719
energy: 2494.3829500500287
energy_per_spring: 0.04093984621274338
max_force: 7.91187551613115e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 7.912e-07 < 1.0e-06."
wall_seconds: 25.001323552
timing:
  network_build_seconds: 0.002453707
  preprocessor_seconds: 0.003603996
  evaluation_seconds: 10.294918699000053
  line_search_seconds: 0
  minimizer_other_seconds: 14.701980197999948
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
