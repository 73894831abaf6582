seed: 7068022877710828836
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.47
realization: 2
lx: 1024
ly: 768
vacancies: 369623
discarded_nodes: 40126
nodes: 376683
free_nodes: 376154
springs: 617708
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28179
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 174900.35425974964
energy: 7779.309840574081
energy_per_spring: 0.012593830483940763
max_force: 0.042526817829660446
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.253e-02."
wall_seconds: 385.51099968
timing:
  network_build_seconds: 0.234646116
  preprocessor_seconds: 0.218134679
  evaluation_seconds: 116.3438625210007
  line_search_seconds: 0
  minimizer_other_seconds: 268.9192878819993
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
  written: 1
checksum: fnv1a64:d5f6a3c3aa644bb0
