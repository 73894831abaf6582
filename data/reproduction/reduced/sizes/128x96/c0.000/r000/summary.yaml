seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 0
lx: 128
ly: 96
vacancies: 0
discarded_nodes: 0
nodes: 12288
free_nodes: 12160
springs: 36608
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 25541
restarts: 0
evaluations: 26599
gradient_evaluations: 26599
initial_energy: 10524.903578258389
energy: 1492.5240784868358
energy_per_spring: 0.04077043483628813
max_force: 8.760735830011523e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 8.761e-07 < 1.0e-06."
wall_seconds: 10.353597296
timing:
  network_build_seconds: 0.003762305
  preprocessor_seconds: 0.011871847
  evaluation_seconds: 3.9718935809999993
  line_search_seconds: 0
  minimizer_other_seconds: 6.369170931999999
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
