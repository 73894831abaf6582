seed: 11256740176067301700
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.49
realization: 2
lx: 256
ly: 192
vacancies: 24084
discarded_nodes: 6272
nodes: 18796
free_nodes: 18653
springs: 29816
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28861
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 8333.671897075119
energy: 403.0635150050168
energy_per_spring: 0.013518363127348297
max_force: 5.388496879595774e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 5.388e-05."
wall_seconds: 15.11373251
timing:
  network_build_seconds: 0.004214287
  preprocessor_seconds: 0.000675062
  evaluation_seconds: 4.549416137999977
  line_search_seconds: 0
  minimizer_other_seconds: 10.563001784000024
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
