seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 2
lx: 256
ly: 48
vacancies: 0
discarded_nodes: 0
nodes: 12288
free_nodes: 12032
springs: 36352
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 17007
restarts: 0
evaluations: 18179
gradient_evaluations: 18179
initial_energy: 10589.124685681993
energy: 1516.9748119150024
energy_per_spring: 0.0417301609791759
max_force: 9.320142162483336e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 9.320e-07 < 1.0e-06."
wall_seconds: 7.833801692
timing:
  network_build_seconds: 0.000920295
  preprocessor_seconds: 0.000986
  evaluation_seconds: 3.003098794999995
  line_search_seconds: 0
  minimizer_other_seconds: 4.829109301000004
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
