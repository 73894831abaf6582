seed: 10456010012594867749
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.495
realization: 2
lx: 256
ly: 192
vacancies: 24330
discarded_nodes: 12613
nodes: 12209
free_nodes: 12079
springs: 19254
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28141
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 5491.877035666148
energy: 239.94689410444596
energy_per_spring: 0.012462184174947852
max_force: 1.1461467981054019e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.146e-05."
wall_seconds: 10.855622572
timing:
  network_build_seconds: 0.005489552
  preprocessor_seconds: 0.000709779
  evaluation_seconds: 3.113322998000011
  line_search_seconds: 0
  minimizer_other_seconds: 7.741178368999988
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
