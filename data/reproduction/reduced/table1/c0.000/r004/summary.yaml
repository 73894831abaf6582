seed: 11441007347287525443
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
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
wall_seconds: 46.505050896
timing:
  network_build_seconds: 0.003629164
  preprocessor_seconds: 0.002949682
  evaluation_seconds: 15.781260434000005
  line_search_seconds: 0
  minimizer_other_seconds: 30.718558146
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
