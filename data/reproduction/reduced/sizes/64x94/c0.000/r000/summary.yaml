seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 0
lx: 64
ly: 94
vacancies: 0
discarded_nodes: 0
nodes: 6016
free_nodes: 5952
springs: 17920
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 20575
restarts: 0
evaluations: 21358
gradient_evaluations: 21358
initial_energy: 5204.8444546909095
energy: 709.6380245651853
energy_per_spring: 0.03960033619225364
max_force: 9.025243320470722e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.025e-07 < 1.0e-06."
wall_seconds: 4.767523307
timing:
  network_build_seconds: 0.001860889
  preprocessor_seconds: 0.007128343
  evaluation_seconds: 2.247632431000015
  line_search_seconds: 0
  minimizer_other_seconds: 2.512252360999985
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
