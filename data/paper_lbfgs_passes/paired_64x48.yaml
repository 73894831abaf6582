# The paired check of paper_lbfgs's fused vector passes (issue 25, part 1):
# the same 16 networks of 64 x 48 per concentration relaxed by the paper's
# protocol with the build before the passes (dc7ccd1) and with the build
# after, compared network by network by scripts/paired_statistics.py
# (data/paper_lbfgs_passes/PROVENANCE.md). The seed is used by no other
# config. One thread per run, so that both builds sum the energy alike.
name: paired_paper_lbfgs_passes
seed: 25001
network:
  lx: 64
  ly: 48
  vacancy_concentrations: [0.0, 0.30, 0.45]
  realizations: 16
relax:
  minimizer: paper_lbfgs
  paper_lbfgs_memory: 5
  paper_max_evaluations: 30000
  force_tolerance: 1.0e-6
  threads: 1
output:
  network: false
