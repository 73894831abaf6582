# The paper's Fig. 3 (w_L for several system sizes), size 512 x 748: no
# vacancies, 4 realisations, the paper's protocol. One of the 15 sizes
# Lx = 512, 1024, 2048 x Ly = 256, 384, 512, 640, 748 the paper considered.
# Run all: bash scripts/reproduce.sh sizes
name: paper_sizes_512x748
seed: 2003
network:
  lx: 512
  ly: 748
  vacancy_concentrations: [0.0]
  realizations: 4
relax:
  minimizer: paper_lbfgs
  paper_lbfgs_memory: 5
  paper_max_evaluations: 30000
  checkpoint_seconds: 300  # a killed run continues from its last checkpoint
  force_tolerance: 1.0e-6
  threads: 2
output:
  network: false
