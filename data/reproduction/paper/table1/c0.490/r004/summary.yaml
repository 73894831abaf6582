seed: 14488640246243417076
experiment_seed: 2002
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
vacancy_concentration: 0.49
realization: 4
lx: 1024
ly: 768
vacancies: 385352
discarded_nodes: 74872
nodes: 326208
free_nodes: 325722
springs: 520422
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28879
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 147648.72298842628
energy: 6364.402948149739
energy_per_spring: 0.012229311881799269
max_force: 0.013504690355523123
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 1.350e-02."
wall_seconds: 351.243807429
timing:
  network_build_seconds: 0.18199444
  preprocessor_seconds: 0.250822409
  evaluation_seconds: 104.47643684799995
  line_search_seconds: 0
  minimizer_other_seconds: 246.49002077100005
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
checksum: fnv1a64:480ed92872655d4c
