seed: 7240815663944716155
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 0
lx: 256
ly: 160
vacancies: 0
discarded_nodes: 0
nodes: 40960
free_nodes: 40704
springs: 122368
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28855
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 35051.912401927955
energy: 4918.672424562406
energy_per_spring: 0.04019574091725293
max_force: 0.06244978927857847
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 6.245e-02."
wall_seconds: 47.906231513
timing:
  network_build_seconds: 0.012519789
  preprocessor_seconds: 0.035685954
  evaluation_seconds: 17.825765811000043
  line_search_seconds: 0
  minimizer_other_seconds: 30.04205586199996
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
