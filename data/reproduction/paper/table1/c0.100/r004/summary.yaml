seed: 15378224849726412945
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.1
realization: 4
lx: 1024
ly: 768
vacancies: 78643
discarded_nodes: 0
nodes: 707789
free_nodes: 706878
springs: 1909153
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28157
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 543764.2684168702
energy: 63712.67441819578
energy_per_spring: 0.03337222025589137
max_force: 2.312077953031001
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.312e+00."
wall_seconds: 352.36955151
timing:
  network_build_seconds: 0.175583676
  preprocessor_seconds: 0.167420923
  evaluation_seconds: 132.9008674430002
  line_search_seconds: 0
  minimizer_other_seconds: 219.2349964249998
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
checksum: fnv1a64:06767ddfebcbe8f5
