seed: 3414740163768528780
experiment_seed: 2002
gelnet_commit: dc7ccd1db6f566932d2e8002a43164127fa49250
vacancy_concentration: 0.1
realization: 0
lx: 1024
ly: 768
vacancies: 78643
discarded_nodes: 0
nodes: 707789
free_nodes: 706870
springs: 1909345
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 29008
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 544328.3269723963
energy: 63407.270775122226
energy_per_spring: 0.03320891236268051
max_force: 0.7480065531937303
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 7.480e-01."
wall_seconds: 1000.445327157
timing:
  network_build_seconds: 0.177699725
  preprocessor_seconds: 0.479604178
  evaluation_seconds: 301.67495727599993
  line_search_seconds: 0
  minimizer_other_seconds: 698.1416690430001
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
  written: 3
checksum: fnv1a64:8cf31e4c11dca55c
