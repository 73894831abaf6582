seed: 13647608954419411079
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.45
realization: 1
lx: 256
ly: 192
vacancies: 22118
discarded_nodes: 1478
nodes: 25556
free_nodes: 25411
springs: 42949
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 27987
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 12219.861010699124
energy: 555.3415868767299
energy_per_spring: 0.012930256510669164
max_force: 0.002177701330219689
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.178e-03."
wall_seconds: 22.893661282
timing:
  network_build_seconds: 0.004532096
  preprocessor_seconds: 0.000898815
  evaluation_seconds: 6.073023625000068
  line_search_seconds: 0
  minimizer_other_seconds: 16.81847667299993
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
