seed: 7068022877710828836
experiment_seed: 2002
gelnet_commit: 9690c90dd8095018f09103931689ed01bf09e1a4
vacancy_concentration: 0.47
realization: 2
lx: 256
ly: 192
vacancies: 23101
discarded_nodes: 2040
nodes: 24011
free_nodes: 23882
springs: 39178
minimizer: paper_lbfgs
threads: 2
lbfgs_rank: 20
iterations: 28369
restarts: 0
evaluations: 30000
gradient_evaluations: 30000
initial_energy: 11105.467949921589
energy: 486.17979949478035
energy_per_spring: 0.012409510426636896
max_force: 0.000444353163162603
force_tolerance: 1e-06
converged: false
termination: max_evaluations
termination_message: "paper_lbfgs reached the evaluation limit of 30000 with max force 4.444e-04."
wall_seconds: 18.461303652
timing:
  network_build_seconds: 0.004382875
  preprocessor_seconds: 0.001751994
  evaluation_seconds: 5.029959368999974
  line_search_seconds: 0
  minimizer_other_seconds: 13.428833519000026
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
