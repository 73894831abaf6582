seed: 8840986381651497845
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0
realization: 2
lx: 256
ly: 192
vacancies: 0
discarded_nodes: 0
nodes: 49152
free_nodes: 48896
springs: 146944
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28329
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 42535.56817817291
energy: 6033.389299924159
energy_per_spring: 0.04105910618959712
max_force: 0.24701217034552742
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.470e-01."
wall_seconds: 47.644200718
timing:
  network_build_seconds: 0.003383571
  preprocessor_seconds: 0.005388832
  evaluation_seconds: 17.430904686000062
  line_search_seconds: 0
  minimizer_other_seconds: 30.205465393999937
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
