seed: 17330969214470462869
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0
realization: 8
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
iterations: 28895
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 42040.656451675764
energy: 6066.330084656432
energy_per_spring: 0.04128327855956304
max_force: 0.19945040350198096
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.995e-01."
wall_seconds: 52.156434591
timing:
  network_build_seconds: 0.00345255
  preprocessor_seconds: 0.005817009
  evaluation_seconds: 21.594654979999973
  line_search_seconds: 0
  minimizer_other_seconds: 30.553694044000025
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
