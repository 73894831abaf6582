# A small 3D experiment (docs/model.md, "The three-dimensional model";
# docs/outputs.md, "3D runs"): FCC (111) layers on a fixed substrate, relaxed
# by lbfgs (the only minimiser that relaxes 3D networks), the surface h(x, y)
# sampled on a square grid and analysed as an AFM image along x and y.
# Runs in seconds: gelnet run config/three_d.yaml --out /tmp/three_d
name: three_d
seed: 2028
network:
  dimension: 3
  lx: 16
  ly: 16
  lz: 12
  vacancy_concentrations: [0.0, 0.2]
  realizations: 2
relax:
  minimizer: lbfgs
  force_tolerance: 1.0e-6
  threads: 1
  quiet: true
analysis:
  samples_per_unit_3d: 16
output:
  network: true
