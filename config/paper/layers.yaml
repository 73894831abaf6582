# The layer-profile question (docs/reproduction.md, "The layer profile"): the
# paper saw "a slight contraction limited to approximately the top 250
# layers" of its 768-row networks, relaxed by its protocol; fully relaxed
# gelnet networks contract uniformly. 256 x 768 keeps the paper's depth at a
# quarter of its width. Run with this config (the paper's protocol) and with
# --set relax.minimizer=preconditioned_lbfgs (converged); compare the two
# c0.000/ensemble/profile.csv. About 10 minutes on 2 cores.
name: paper_layers
seed: 2004
network:
  lx: 256
  ly: 768
  vacancy_concentrations: [0.0]
  realizations: 2
relax:
  minimizer: paper_lbfgs
  paper_lbfgs_memory: 5
  paper_max_evaluations: 30000
  checkpoint_seconds: 300  # a killed run continues from its last checkpoint
  force_tolerance: 1.0e-6
  threads: 1
output:
  network: false
