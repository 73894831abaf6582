# The paper's Fig. 4 (bulk density ratio R(L)) and Fig. 2 (a bulk detail):
# 512 x 384 (the paper: 1024 x 768; the sides halved) without vacancies, 8
# realisations, the paper's protocol, seed 2002 (Table I's). About 35
# minutes on 2 cores. Run: bash scripts/reproduce.sh --reduced bulk
name: paper_bulk_reduced
seed: 2002
network:
  lx: 512
  ly: 384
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
