seed: 14360793830803321245
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 2
lx: 256
ly: 187
vacancies: 0
discarded_nodes: 0
nodes: 47872
free_nodes: 47616
springs: 143104
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28752
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 41129.65830584754
energy: 5806.087844447643
energy_per_spring: 0.04057250562141969
max_force: 0.4326457509560792
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.326e-01."
wall_seconds: 61.135184287
timing:
  network_build_seconds: 0.005073277
  preprocessor_seconds: 0.003508687
  evaluation_seconds: 22.982480106000168
  line_search_seconds: 0
  minimizer_other_seconds: 38.14595426199983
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
