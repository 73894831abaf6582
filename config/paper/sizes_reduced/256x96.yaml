# Fig. 3 reduced (w_L for several system sizes), size 256 x 96: the
# paper's 15 sizes (Lx = 512, 1024, 2048 x Ly = 256, 384, 512, 640, 748)
# divided by 4; no vacancies, 4 realisations, the paper's protocol.
# Run all: bash scripts/reproduce.sh --reduced sizes
name: paper_sizes_reduced_256x96
seed: 2003
network:
  lx: 256
  ly: 96
  vacancy_concentrations: [0.0]
  realizations: 4
relax:
  minimizer: paper_lbfgs
  paper_lbfgs_memory: 5
  paper_max_evaluations: 30000
  force_tolerance: 1.0e-6
  threads: 2
output:
  network: false
