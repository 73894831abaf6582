seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 2
lx: 128
ly: 32
vacancies: 0
discarded_nodes: 0
nodes: 4096
free_nodes: 3968
springs: 12032
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 7347
restarts: 0
evaluations: 7779
gradient_evaluations: 7779
initial_energy: 3519.8544739145063
energy: 519.8147278097113
energy_per_spring: 0.04320268681929116
max_force: 7.064180882476734e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 7.064e-07 < 1.0e-06."
wall_seconds: 1.52473251
timing:
  network_build_seconds: 0.000414672
  preprocessor_seconds: 0.000706522
  evaluation_seconds: 0.806886589000004
  line_search_seconds: 0
  minimizer_other_seconds: 0.716902500999996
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
