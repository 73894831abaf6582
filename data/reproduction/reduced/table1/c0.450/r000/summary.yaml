seed: 16720021455327928958
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.45
realization: 0
lx: 256
ly: 192
vacancies: 22118
discarded_nodes: 1673
nodes: 25361
free_nodes: 25214
springs: 42523
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28599
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 12036.103449706154
energy: 538.7476158309698
energy_per_spring: 0.012669558023445425
max_force: 0.0022787508354559505
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.279e-03."
wall_seconds: 20.893099636
timing:
  network_build_seconds: 0.004631594
  preprocessor_seconds: 0.00114032
  evaluation_seconds: 5.236219748000013
  line_search_seconds: 0
  minimizer_other_seconds: 15.654870888999987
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
