# Small fixed experiment whose exponents are stored in
# data/regression/hurst_table.csv and checked by ctest (label "regression").
# One thread so the reference minimiser is deterministic.
name: regression
seed: 2002
network:
  lx: 32
  ly: 24
  vacancy_concentrations: [0.0, 0.3]
  realizations: 2
relax:
  minimizer: lbfgs
  force_tolerance: 1.0e-6
  threads: 1
  quiet: true
output:
  network: false
