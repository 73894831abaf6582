seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 3
lx: 256
ly: 80
vacancies: 0
discarded_nodes: 0
nodes: 20480
free_nodes: 20224
springs: 60928
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28541
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 17313.672284488654
energy: 2471.5940443565146
energy_per_spring: 0.04056581611667073
max_force: 2.9516310814685018e-05
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 2.952e-05."
wall_seconds: 23.910566906
timing:
  network_build_seconds: 0.001736574
  preprocessor_seconds: 0.000853169
  evaluation_seconds: 10.401690514999988
  line_search_seconds: 0
  minimizer_other_seconds: 13.507221170000012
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
  refreshes:
    []
