# Table I at 64 x 48 with the paper's ensemble (10 realisations, 13 at 49.5%)
# and protocol: the statistical test against the paper's Table I that CI runs
# (ctest label "paper": scripts/check_table1.py with
# data/paper/known_differences.csv). About 2 minutes on 2 cores.
name: paper_table1_ci
seed: 2002
network:
  lx: 64
  ly: 48
  vacancy_concentrations: [0.0, 0.10, 0.20, 0.30, 0.40, 0.45, 0.47, 0.49, 0.495]
  realizations: 10
  realizations_by_concentration: [10, 10, 10, 10, 10, 10, 10, 10, 13]
relax:
  minimizer: paper_lbfgs
  paper_lbfgs_memory: 5
  paper_max_evaluations: 30000
  force_tolerance: 1.0e-6
  threads: 2
output:
  network: false
