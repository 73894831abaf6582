seed: 18407780969020584005
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.2
realization: 7
lx: 256
ly: 192
vacancies: 9830
discarded_nodes: 1
nodes: 39321
free_nodes: 39127
springs: 93981
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28961
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 26695.74894490431
energy: 2354.894221657576
energy_per_spring: 0.025057130927076496
max_force: 0.13746121935443428
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.375e-01."
wall_seconds: 48.695620405
timing:
  network_build_seconds: 0.00411516
  preprocessor_seconds: 0.001506511
  evaluation_seconds: 20.28119322500004
  line_search_seconds: 0
  minimizer_other_seconds: 28.410832620999958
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
