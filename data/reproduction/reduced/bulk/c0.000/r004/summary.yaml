seed: 11441007347287525443
experiment_seed: 2002
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 4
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
iterations: 28605
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 41670.19312035049
energy: 5841.735165706085
energy_per_spring: 0.039754839705643544
max_force: 0.12711075769375996
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.271e-01."
wall_seconds: 50.80296348
timing:
  network_build_seconds: 0.00375976
  preprocessor_seconds: 0.002587239
  evaluation_seconds: 17.436693878000007
  line_search_seconds: 0
  minimizer_other_seconds: 33.361271677999994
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
