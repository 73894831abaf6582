seed: 1401217089739925430
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.45
realization: 9
lx: 256
ly: 192
vacancies: 22118
discarded_nodes: 1170
nodes: 25864
free_nodes: 25726
springs: 43498
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28208
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 12773.428039846369
energy: 587.7589126558419
energy_per_spring: 0.013512320397623841
max_force: 0.002033003916620868
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.033e-03."
wall_seconds: 20.188173747
timing:
  network_build_seconds: 0.004517929
  preprocessor_seconds: 0.000994525
  evaluation_seconds: 5.029252080999983
  line_search_seconds: 0
  minimizer_other_seconds: 15.157103878000017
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
