seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 1
lx: 512
ly: 128
vacancies: 0
discarded_nodes: 0
nodes: 65536
free_nodes: 65024
springs: 195584
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28535
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 55572.37731298158
energy: 7955.354092361075
energy_per_spring: 0.040674871627336975
max_force: 0.5052367267347196
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 5.052e-01."
wall_seconds: 101.239002819
timing:
  network_build_seconds: 0.010284705
  preprocessor_seconds: 0.014269237
  evaluation_seconds: 43.03539592399998
  line_search_seconds: 0
  minimizer_other_seconds: 58.17557968400002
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
