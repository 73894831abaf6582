seed: 4577112658495650411
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.45
realization: 3
lx: 1024
ly: 768
vacancies: 353894
discarded_nodes: 22547
nodes: 409991
free_nodes: 409383
springs: 690701
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28845
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 196677.9722398629
energy: 8991.857315819676
energy_per_spring: 0.013018451277498767
max_force: 0.07810390468314327
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 7.810e-02."
wall_seconds: 284.132644613
timing:
  network_build_seconds: 0.154471673
  preprocessor_seconds: 0.147594395
  evaluation_seconds: 82.6532908310004
  line_search_seconds: 0
  minimizer_other_seconds: 201.27709374299963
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
checksum: fnv1a64:12b7cbe5ca8c5a8d
