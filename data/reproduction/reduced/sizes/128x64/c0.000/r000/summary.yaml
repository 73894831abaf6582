seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 0
lx: 128
ly: 64
vacancies: 0
discarded_nodes: 0
nodes: 8192
free_nodes: 8064
springs: 24320
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 16726
restarts: 0
evaluations: 17405
gradient_evaluations: 17405
initial_energy: 7057.9093911370755
energy: 1006.0195158731457
energy_per_spring: 0.041365934040836584
max_force: 8.305136496022936e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 8.305e-07 < 1.0e-06."
wall_seconds: 4.403403922
timing:
  network_build_seconds: 0.00243939
  preprocessor_seconds: 0.008141973
  evaluation_seconds: 1.6116827709999952
  line_search_seconds: 0
  minimizer_other_seconds: 2.7827559440000043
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
