name: three_d_study
seed: 2030
network:
  dimension: 3
  lx: 24
  ly: 24
  lz: 18
  rest_length_distribution: by_dimension
  gamma: 0.3183098861837907
  vacancy_concentrations: [0, 0.2, 0.4, 0.6]
  realizations: 4
  realizations_by_concentration: []
relax:
  minimizer: lbfgs
  force_tolerance: 1.0e-06
  max_iterations: 200000
  max_wall_seconds: 300
  checkpoint_seconds: 60
  memory_limit_gb: 0
  lbfgs_rank: 20
  approximate_eigenvalue_scaling: true
  line_search: wolfe
  line_search_interpolation: cubic
  sufficient_decrease: 0.0001
  sufficient_curvature_decrease: 0.9
  max_step_contraction: 0.001
  min_step_contraction: 0.6
  max_step_expansion: 10
  min_step_size: 1.0e-09
  max_line_search_iterations: 20
  max_direction_restarts: 5
  nonlinear_cg: polak_ribiere
  trust_region_strategy: levenberg_marquardt
  fire_dt_start: 0.002
  fire_dt_max: 0.02
  fire_dt_min: 4.0e-05
  fire_n_delay: 20
  fire_f_inc: 1.1
  fire_f_dec: 0.5
  fire_alpha_start: 0.25
  fire_f_alpha: 0.999
  fire_max_step: 0.1
  fire_n_negative_max: 2000
  paper_lbfgs_memory: 5
  paper_max_evaluations: 30000
  preconditioned_lbfgs_rank: 5
  preconditioner: cholesky_clipped
  factor_ordering: metis
  factor_precision: half
  preconditioner_shift: 1.0e-06
  preconditioner_vacancy_shift: 0.01
  preconditioner_initial_shift: 0
  preconditioner_vacancy_initial_shift: 0
  refresh_forces: [0.01, 0.0001]
  preconditioner_transverse_stiffness: 0
  preconditioner_vacancy_transverse_stiffness: 0.1
  preconditioner_shift_scope: all
  preconditioner_vacancy_shift_scope: floppy
  refresh_stall_iterations: 0
  refresh_vacancy_stall_iterations: 300
  refresh_full_hessian: false
  preconditioned_warmup_force: 0
  preconditioned_warmup_iterations: 0
  preconditioned_vacancy_warmup_iterations: 300
  newton_max_step: 0.25
  newton_tr_initial_radius: 1
  newton_tr_accept_ratio: 0.01
  newton_tr_cg_tolerance: 0.5
  newton_tr_max_cg_iterations: 1000
  newton_tr_warmup_force: 0
  newton_tr_refactorize_every: 1
  flow_initial_time_step: 0.02
  flow_error_tolerance: 0.01
  flow_max_step_growth: 4
  flow_subproblem_tolerance: 0.1
  flow_max_subproblem_iterations: 1000
  function_tolerance: 0
  parameter_tolerance: 0
  max_restarts: 20
  threads: 1
  progress_interval_seconds: 10
  trace_every_iteration: false
  quiet: false
analysis:
  enabled: true
  samples_per_unit_3d: 16
  q: [0.5, 1, 1.5, 2, 2.5]
  lags_per_octave: 4
  widths_per_octave: 4
  crossover_hurst: 0.3
  saturation_fraction: 0.125
  tip:
    shape: none
    radius: 1
    half_angle: 20
    width: 1
    file: ""
  image:
    subtract_plane: false
    row_level_order: 1
  tips:
    - {shape: none, radius: 1, half_angle: 20, width: 1, file: ""}
    - {shape: running_average, radius: 1, half_angle: 20, width: 1, file: ""}
    - {shape: paraboloid, radius: 1, half_angle: 20, width: 1, file: ""}
    - {shape: paraboloid, radius: 4, half_angle: 20, width: 1, file: ""}
output:
  network: false
