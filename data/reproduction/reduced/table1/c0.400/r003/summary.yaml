seed: 14467289678881667381
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.4
realization: 3
lx: 256
ly: 192
vacancies: 19661
discarded_nodes: 399
nodes: 29092
free_nodes: 28951
springs: 52738
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28091
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 15460.180660348366
energy: 788.6863137156877
energy_per_spring: 0.014954801352263788
max_force: 0.03141206069697291
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.141e-02."
wall_seconds: 27.998331102
timing:
  network_build_seconds: 0.004160665
  preprocessor_seconds: 0.001774466
  evaluation_seconds: 9.399760504000009
  line_search_seconds: 0
  minimizer_other_seconds: 18.595708790999993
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
