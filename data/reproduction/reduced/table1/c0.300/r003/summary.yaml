seed: 2312074437344930941
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.3
realization: 3
lx: 256
ly: 192
vacancies: 14746
discarded_nodes: 51
nodes: 34355
free_nodes: 34185
springs: 71921
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 29046
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 20198.095710301717
energy: 1329.3095959162995
energy_per_spring: 0.01848291313964349
max_force: 0.02143832072351298
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.144e-02."
wall_seconds: 31.013877239
timing:
  network_build_seconds: 0.004366214
  preprocessor_seconds: 0.00122983
  evaluation_seconds: 10.073725548000063
  line_search_seconds: 0
  minimizer_other_seconds: 20.937702212999938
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
