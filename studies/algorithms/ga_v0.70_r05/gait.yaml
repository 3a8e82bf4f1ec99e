gait:
  gait: exponential
  period: 1.0
  ramp_time: 1.0
  wavelength: 1.4444444444444442
  offset: 0.0
  amplitude: 0.06349206349206349
  exponent: 2.047244094488189
metrics:
  steady:
    speed: 0.7003059274238599
    power_abs: 2.930427275012254
    power_net: 1.2943292318244282
    te_abs: 0.23897741240513515
    te_net: 0.5410570279995456
    strouhal: 0.46188365382880403
    t_steady: 7.0
    joint_power_peak: 1.1758276914207186
    tail_amplitude: 0.32345986055650167
    turn_rate: 0.00026390531158948516
    converged: true
    cycles: 7
    frequency: 1.0
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/ga_v0.70_r05'
  seed: 3005
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.23897741240513515
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 75.22
