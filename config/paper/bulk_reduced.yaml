# The paper's Fig. 4 (bulk density ratio R(L)) and Fig. 2 (a bulk detail):
# 256 x 192 (the paper: 1024 x 768) without vacancies, 8 realisations, the paper's protocol. The
# seed is Table I's, so these are Table I's first eight c = 0 networks.
# About 6 minutes on 2 cores. Run: bash scripts/reproduce.sh --reduced bulk
name: paper_bulk_reduced
seed: 2002
network:
  lx: 256
  ly: 192
  vacancy_concentrations: [0.0]
  realizations: 8
relax:
  minimizer: paper_lbfgs
  paper_lbfgs_memory: 5
  paper_max_evaluations: 30000
  force_tolerance: 1.0e-6
  threads: 2
output:
  network: true
