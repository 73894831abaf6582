seed: 1933405586537274251
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0
realization: 6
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
iterations: 27507
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 42059.08854826591
energy: 5989.834333547492
energy_per_spring: 0.040762700985052074
max_force: 1.0296582192484625
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.030e+00."
wall_seconds: 54.58014138
timing:
  network_build_seconds: 0.003630346
  preprocessor_seconds: 0.001975596
  evaluation_seconds: 22.023306959000124
  line_search_seconds: 0
  minimizer_other_seconds: 32.552515555999875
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
