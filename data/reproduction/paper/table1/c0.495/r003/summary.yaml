seed: 15315062758706175347
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.495
realization: 3
lx: 1024
ly: 768
vacancies: 389284
discarded_nodes: 102480
nodes: 294668
free_nodes: 294139
springs: 467510
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28323
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 133502.15831364485
energy: 5596.897420436586
energy_per_spring: 0.01197171701233468
max_force: 0.026433017297652347
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.643e-02."
wall_seconds: 220.607385634
timing:
  network_build_seconds: 0.125503469
  preprocessor_seconds: 0.190365177
  evaluation_seconds: 65.70572927799999
  line_search_seconds: 0
  minimizer_other_seconds: 154.69101462999998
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
checksum: fnv1a64:6c0454bcaac4238a
