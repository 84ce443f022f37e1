# Every section of the configuration with its default values.
vehicle:
  length: 4.508
  width: 1.61
  v_max: 50.8
sampling:
  t_min: 1.5
  t_max: 3.0
  t_count: 4
  d_min: -3.0
  d_max: 3.0
  d_count: 4
  v_min: 0.0
  v_max: 20.0
  v_count: 4
horizon:
  steps: 30
  dt: 0.1
cost:
  w_ref: 1.0
  w_vel: 1.0
  velocity_exponent: 2
  w_prox: 1.0
  prox_distance: 2.0
  w_target: 10.0
reference:
  ds: 0.5
  smoothing_length: 2.0
  keep_curves: true
  kappa_max: 0.15
  projection_width: 5.0
collision:
  check_all: false
  prune: true
  road_tolerance: 0.1
