# Small fixed experiment whose results are stored in data/regression/<minimizer>/
# (hurst_table.csv, saturation.csv, crossover.csv) and checked by ctest (label
# "regression") once per minimiser: the reference `lbfgs`, the default
# `preconditioned_lbfgs` and the paper's protocol `paper_lbfgs`, chosen on the command line with
# --set relax.minimizer=<minimizer> (scripts/regenerate_regression.sh).
# One thread, so every run of the same build is bit-for-bit deterministic.
name: regression
seed: 2002
network:
  lx: 32
  ly: 24
  vacancy_concentrations: [0.0, 0.3]
  realizations: 2
relax:
  force_tolerance: 1.0e-6
  threads: 1
  quiet: true
output:
  network: false
