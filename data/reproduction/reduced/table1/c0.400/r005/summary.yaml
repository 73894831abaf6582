seed: 13637770863892320143
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.4
realization: 5
lx: 256
ly: 192
vacancies: 19661
discarded_nodes: 410
nodes: 29081
free_nodes: 28928
springs: 52632
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28444
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 14805.660926095064
energy: 761.6783011915702
energy_per_spring: 0.014471771948464246
max_force: 0.04572619896549004
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.573e-02."
wall_seconds: 30.874592468
timing:
  network_build_seconds: 0.005787323
  preprocessor_seconds: 0.001391644
  evaluation_seconds: 10.963030814000053
  line_search_seconds: 0
  minimizer_other_seconds: 19.90874421199995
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
