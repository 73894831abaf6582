seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 2
lx: 256
ly: 128
vacancies: 0
discarded_nodes: 0
nodes: 32768
free_nodes: 32512
springs: 97792
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28396
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 28089.54151907936
energy: 3930.5087094753185
energy_per_spring: 0.04019253834132975
max_force: 0.09488166514532763
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 9.488e-02."
wall_seconds: 40.99253692
timing:
  network_build_seconds: 0.003407236
  preprocessor_seconds: 0.003170528
  evaluation_seconds: 18.005578526000036
  line_search_seconds: 0
  minimizer_other_seconds: 22.982149324999966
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
