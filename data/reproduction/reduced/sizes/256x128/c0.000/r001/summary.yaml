seed: 12380339738159738901
experiment_seed: 2003
gelnet_commit: 68c9cb0fc1628df28407c8c3a30aaefb209329b3
vacancy_concentration: 0
realization: 1
lx: 256
ly: 128
vacancies: 0
discarded_nodes: 0
nodes: 32768
free_nodes: 32512
springs: 97792
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28482
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 27875.712176689973
energy: 3988.5471328450462
energy_per_spring: 0.040786026800198855
max_force: 0.31276792648697116
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 3.128e-01."
wall_seconds: 40.983515628
timing:
  network_build_seconds: 0.006779965
  preprocessor_seconds: 0.002191833
  evaluation_seconds: 18.783587679999943
  line_search_seconds: 0
  minimizer_other_seconds: 22.19559578000006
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
