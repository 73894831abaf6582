seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 0
lx: 256
ly: 64
vacancies: 0
discarded_nodes: 0
nodes: 16384
free_nodes: 16128
springs: 48640
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 20214
restarts: 0
evaluations: 21179
gradient_evaluations: 21179
initial_energy: 13881.342936168783
energy: 1999.6703833116624
energy_per_spring: 0.04111164439374306
max_force: 7.229665806851582e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 7.230e-07 < 1.0e-06."
wall_seconds: 20.360235926
timing:
  network_build_seconds: 0.010246402
  preprocessor_seconds: 0.036181858
  evaluation_seconds: 12.20318754700003
  line_search_seconds: 0
  minimizer_other_seconds: 8.117429319999967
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
