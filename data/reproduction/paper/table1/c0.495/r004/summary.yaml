seed: 6818301642038490748
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.495
realization: 4
lx: 1024
ly: 768
vacancies: 389284
discarded_nodes: 136848
nodes: 260300
free_nodes: 259783
springs: 412575
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28478
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 118290.72188570947
energy: 4920.172428940662
energy_per_spring: 0.011925522460014935
max_force: 0.01542042165815613
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.542e-02."
wall_seconds: 153.640683338
timing:
  network_build_seconds: 0.109225253
  preprocessor_seconds: 0.037627587
  evaluation_seconds: 45.786934629000285
  line_search_seconds: 0
  minimizer_other_seconds: 107.80119281299972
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
checksum: fnv1a64:d78f5aca7444cb5f
