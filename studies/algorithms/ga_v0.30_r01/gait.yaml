gait:
  gait: exponential
  period: 2.142857142857143
  ramp_time: 1.0
  wavelength: 1.5333333333333332
  offset: 0.0
  amplitude: 0.03968253968253968
  exponent: 2.440944881889764
metrics:
  steady:
    speed: 0.30128830285953323
    power_abs: 0.20178252651459272
    power_net: 0.08455618968439729
    te_abs: 1.4931337616973706
    te_net: 3.563172654587206
    strouhal: 0.41898875119135576
    t_steady: .nan
    joint_power_peak: 0.07790879617058678
    tail_amplitude: 0.2705065923507403
    turn_rate: -3.414865666281908e-08
    converged: true
    cycles: 4.5
    status: limit_cycle
    residual: 1.7373874130427084e-07
    power_abs_total: 0.10628080886428236
    frequency: 0.4666666666666667
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/ga_v0.30_r01'
  seed: 2001
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 1.4931337616973706
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 18.49
