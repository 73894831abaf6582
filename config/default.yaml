# The default experiment: small enough to finish in about a minute on a
# 2-core machine, large enough to show the effect of vacancies.
name: default
seed: 12345                      # realisation r at concentration c gets its own derived seed
network:
  lx: 64
  ly: 48
  gamma: 0.3183098861837907      # 1/pi: zero mean force of a unit-length spring
  vacancy_concentrations: [0.0, 0.3]
  realizations: 2
relax:
  minimizer: lbfgs
  force_tolerance: 1.0e-6
  max_iterations: 200000
  lbfgs_rank: 20
  threads: 2
output:
  network: true                  # write network.h5 per realisation
