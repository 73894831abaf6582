seed: 942532456976989697
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.49
realization: 3
lx: 1024
ly: 768
vacancies: 385352
discarded_nodes: 87178
nodes: 313902
free_nodes: 313404
springs: 501052
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28361
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 143155.63391082978
energy: 6104.798265587623
energy_per_spring: 0.01218396147622926
max_force: 0.03548735368969813
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.549e-02."
wall_seconds: 267.493556577
timing:
  network_build_seconds: 0.206959
  preprocessor_seconds: 0.117181405
  evaluation_seconds: 80.61953316000039
  line_search_seconds: 0
  minimizer_other_seconds: 186.73413127099963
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
checksum: fnv1a64:fd35b0446df2e1e2
