# A first study of the 3D model (docs/model.md, "The three-dimensional
# model"): H_q of the surface h(x, y) along x and y at four vacancy
# concentrations, bare and through AFM tips, 4 realisations each. 24 x 24
# rows and columns per layer, 18 layers (10,368 nodes at c = 0), relaxed by
# lbfgs (the only minimiser for 3D networks so far) to max force 1e-6 or
# 5 minutes per network. FCC loses connectivity at about 80% vacancies and
# central-force rigidity well before that, so c = 0.6 is floppy.
# About an hour on one core:
#   gelnet run config/three_d_study.yaml --out results/three_d_study
#   /usr/bin/python3 scripts/three_d_figures.py results/three_d_study
name: three_d_study
seed: 2030
network:
  dimension: 3
  lx: 24
  ly: 24
  lz: 18
  vacancy_concentrations: [0.0, 0.2, 0.4, 0.6]
  realizations: 4
relax:
  minimizer: lbfgs
  force_tolerance: 1.0e-6
  max_wall_seconds: 300
  checkpoint_seconds: 60
  threads: 1
analysis:
  samples_per_unit_3d: 16
  tips:
    - {shape: none}
    - {shape: running_average, width: 1}
    - {shape: paraboloid, radius: 1}
    - {shape: paraboloid, radius: 4}
output:
  network: false
