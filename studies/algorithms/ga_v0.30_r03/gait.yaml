gait:
  gait: exponential
  period: 2.015873015873016
  ramp_time: 1.0
  wavelength: 1.622222222222222
  offset: 0.0
  amplitude: 0.015873015873015872
  exponent: 3.6220472440944884
metrics:
  steady:
    speed: 0.3044272376122498
    power_abs: 0.16919997808210835
    power_net: 0.08620190805348923
    te_abs: 1.7992155853857097
    te_net: 3.5315603156179485
    strouhal: 0.4214119420346271
    t_steady: .nan
    joint_power_peak: 0.06901233886110761
    tail_amplitude: 0.2586148844940113
    turn_rate: -2.7624169879462355e-08
    converged: true
    cycles: 4.5
    status: limit_cycle
    residual: 1.1165966032009988e-07
    power_abs_total: 0.10341962435765906
    frequency: 0.49606299212598426
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/ga_v0.30_r03'
  seed: 2003
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 1.7992155853857097
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 26.02
