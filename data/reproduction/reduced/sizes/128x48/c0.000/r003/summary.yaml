seed: 5098026761986996538
experiment_seed: 2003
gelnet_commit: 4e2e0f9fa037d8309530f7188bd1bcfc662075b4
vacancy_concentration: 0
realization: 3
lx: 128
ly: 48
vacancies: 0
discarded_nodes: 0
nodes: 6144
free_nodes: 6016
springs: 18176
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 7038
restarts: 0
evaluations: 7320
gradient_evaluations: 7320
initial_energy: 5119.565397121273
energy: 764.0831742278926
energy_per_spring: 0.04203802675109444
max_force: 5.942247340295914e-07
force_tolerance: 1e-06
converged: true
termination: force_tolerance
termination_message: "paper_lbfgs met the force tolerance: max force 5.942e-07 < 1.0e-06."
wall_seconds: 1.591692097
timing:
  network_build_seconds: 0.00060985
  preprocessor_seconds: 0.000861775
  evaluation_seconds: 0.7261670390000028
  line_search_seconds: 0
  minimizer_other_seconds: 0.8644273479999973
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
