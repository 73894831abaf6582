seed: 14891082267068212442
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.495
realization: 12
lx: 256
ly: 192
vacancies: 24330
discarded_nodes: 6468
nodes: 18354
free_nodes: 18218
springs: 29162
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28573
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 8413.69461913736
energy: 379.49514070310386
energy_per_spring: 0.013013344102019883
max_force: 2.2274542721523183e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.227e-05."
wall_seconds: 14.841854165
timing:
  network_build_seconds: 0.004299457
  preprocessor_seconds: 0.000875871
  evaluation_seconds: 4.4092734069999775
  line_search_seconds: 0
  minimizer_other_seconds: 10.430986542000023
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
