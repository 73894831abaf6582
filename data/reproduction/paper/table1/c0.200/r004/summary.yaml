seed: 5697702938063259759
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.2
realization: 4
lx: 1024
ly: 768
vacancies: 157286
discarded_nodes: 52
nodes: 629094
free_nodes: 628286
springs: 1508709
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28437
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 435027.7763818741
energy: 38479.02976512926
energy_per_spring: 0.02550460676321892
max_force: 0.701380888362162
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 7.014e-01."
wall_seconds: 277.301242846
timing:
  network_build_seconds: 0.162338767
  preprocessor_seconds: 0.18441715
  evaluation_seconds: 97.45788232200006
  line_search_seconds: 0
  minimizer_other_seconds: 179.61241448599998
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
  flow_steps: 0
  flow_rejected_steps: 0
  flow_time: 0
  refreshes:
    []
checkpoints:
  resumed: false
  resumed_at_iteration: 0
  written: 0
checksum: fnv1a64:eaee75f7dfdb52cf
