# Table I reduced to 256 x 192 (the paper: 1024 x 768), with the paper's ensemble: H_q at
# L = 2^-3.5 for nine vacancy concentrations, 10 realisations (13 at 49.5%), relaxed
# by the paper's protocol (minimizer paper_lbfgs: Liu-Nocedal L-BFGS from the
# lattice start, at most 3e4 energy-and-gradient evaluations).
# 256 x 192 (a quarter of the side) is the largest such lattice whose 93 networks
# finish in about an hour on 2 cores (3e4 evaluations at 0.3-1.4 ms each).
# Run: bash scripts/reproduce.sh --reduced table1
name: paper_table1_reduced
seed: 2002
network:
  lx: 256
  ly: 192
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
  network: true                  # Fig. 1, Fig. 2 and the jump-removed analysis (Fig. 8b) read them
