# What an AFM tip sees of the model surface: the paper's networks at a quarter
# of its size (256 x 192) at 0, 40 and 49.5% vacancies, relaxed by the
# paper's protocol, and every surface analysed through a sweep of tips:
# running averages (the paper's suggestion) and the exact image a paraboloid
# or a cone records (grey-scale dilation), from far below to far above the
# lattice spacing (1). Results: OUT/tip_sweep.csv (one row per tip and
# concentration) and OUT/tips/NN_LABEL/ (the usual files per tip).
# The seed and the network keys are those of config/paper/table1_reduced.yaml,
# so these are the same networks as that study's rows at c = 0, 0.4, 0.495.
# About 25 minutes on 2 cores:
#   gelnet run config/tips/tip_sweep.yaml --out results/tip_sweep
# or, on that study's stored networks, the analysis alone (a minute):
#   gelnet analyze results/paper_reduced/table1 --out results/tip_sweep \
#     --set "analysis.tips=$(grep -A100 '^  tips:' config/tips/tip_sweep.yaml ...)"
# (benchmarks/studies/tip_study.sh does the latter and stores the tables in data/).
name: tip_sweep
seed: 2002
network:
  lx: 256
  ly: 192
  vacancy_concentrations: [0.0, 0.40, 0.495]
  realizations_by_concentration: [10, 10, 13]
relax:
  minimizer: paper_lbfgs
  paper_lbfgs_memory: 5
  paper_max_evaluations: 30000
  force_tolerance: 1.0e-6
  threads: 2
analysis:
  tips:
    - {shape: none}
    - {shape: running_average, width: 0.25}
    - {shape: running_average, width: 0.5}
    - {shape: running_average, width: 1}
    - {shape: running_average, width: 2}
    - {shape: running_average, width: 4}
    - {shape: running_average, width: 8}
    - {shape: paraboloid, radius: 0.125}
    - {shape: paraboloid, radius: 0.25}
    - {shape: paraboloid, radius: 0.5}
    - {shape: paraboloid, radius: 1}
    - {shape: paraboloid, radius: 2}
    - {shape: paraboloid, radius: 4}
    - {shape: paraboloid, radius: 8}
    - {shape: paraboloid, radius: 16}
    - {shape: cone, radius: 0.5, half_angle: 20}
    - {shape: cone, radius: 2, half_angle: 20}
output:
  network: true
