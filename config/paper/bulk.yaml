# The paper's Fig. 4 (bulk density ratio R(L)) and Fig. 2 (a bulk detail):
# 1024 x 768 without vacancies, 8 realisations, the paper's protocol. The
# seed is Table I's, so these are Table I's first eight c = 0 networks.
# Run: bash scripts/reproduce.sh bulk
name: paper_bulk
seed: 2002
network:
  lx: 1024
  ly: 768
  vacancy_concentrations: [0.0]
  realizations: 8
relax:
  minimizer: paper_lbfgs
  paper_lbfgs_memory: 5
  paper_max_evaluations: 30000
  checkpoint_seconds: 300  # a killed run continues from its last checkpoint
  force_tolerance: 1.0e-6
  threads: 2
output:
  network: true
