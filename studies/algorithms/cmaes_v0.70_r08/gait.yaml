gait:
  gait: exponential
  period: 1.0000000000000009
  ramp_time: 1.0
  wavelength: 1.492274914408523
  offset: 0.0
  amplitude: 0.04083601242560893
  exponent: 2.7165353689403613
metrics:
  steady:
    speed: 0.6999999999149835
    power_abs: 2.6382120254791084
    power_net: 1.4714213841017092
    te_abs: 0.26533121415359373
    te_net: 0.4757304790308779
    strouhal: 0.48838380430462186
    t_steady: 7.000000000000006
    joint_power_peak: 1.0222772162861427
    tail_amplitude: 0.3418686629717149
    turn_rate: 0.00019137255555271
    converged: true
    cycles: 7
    frequency: 0.9999999999999991
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.70_r08'
  seed: 5008
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.26533121408131577
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 55.17
