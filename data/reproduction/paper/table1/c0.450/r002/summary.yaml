seed: 13583557369156927582
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.45
realization: 2
lx: 1024
ly: 768
vacancies: 353894
discarded_nodes: 21918
nodes: 410620
free_nodes: 410067
springs: 691570
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 29060
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 195678.682969641
energy: 8970.559509146397
energy_per_spring: 0.012971296483575628
max_force: 0.0198674650499836
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.987e-02."
wall_seconds: 549.353797067
timing:
  network_build_seconds: 0.236290602
  preprocessor_seconds: 0.173947907
  evaluation_seconds: 162.37223565299934
  line_search_seconds: 0
  minimizer_other_seconds: 386.7267778510007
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
checksum: fnv1a64:c9ea5bd0d89da227
