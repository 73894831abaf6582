seed: 5734799128620067868
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0
realization: 9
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
iterations: 28915
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 41747.71337778595
energy: 5876.325234040482
energy_per_spring: 0.039990235967718876
max_force: 0.05463840817110186
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 5.464e-02."
wall_seconds: 57.644513911
timing:
  network_build_seconds: 0.005644324
  preprocessor_seconds: 0.005159699
  evaluation_seconds: 25.274227969000044
  line_search_seconds: 0
  minimizer_other_seconds: 32.36261913399996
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
