# Table I of the paper at its size and ensemble: H_q at L = 2^-3.5 for nine
# vacancy concentrations, 1024 x 768, 10 realisations (13 at 49.5%), relaxed
# by the paper's protocol (minimizer paper_lbfgs: Liu-Nocedal L-BFGS from the
# lattice start, at most 3e4 energy-and-gradient evaluations).
# About 15-25 min per network on 2 cores, 93 networks: about 30 h in all
# (docs/reproduction.md). Run it with: bash scripts/reproduce.sh table1
name: paper_table1
seed: 2002
network:
  lx: 1024
  ly: 768
  vacancy_concentrations: [0.0, 0.10, 0.20, 0.30, 0.40, 0.45, 0.47, 0.49, 0.495]
  realizations: 10
  realizations_by_concentration: [10, 10, 10, 10, 10, 10, 10, 10, 13]
relax:
  minimizer: paper_lbfgs
  paper_lbfgs_memory: 5
  paper_max_evaluations: 30000
  checkpoint_seconds: 300  # a killed run continues from its last checkpoint
  force_tolerance: 1.0e-6
  threads: 2
output:
  network: true                  # Fig. 1, Fig. 2 and the jump-removed analysis (Fig. 8b) read them
