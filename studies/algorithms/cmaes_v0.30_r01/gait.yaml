gait:
  gait: exponential
  period: 1.4421389373628117
  ramp_time: 1.0
  wavelength: 1.2805229040676602
  offset: 0.0
  amplitude: 0.00014743228285035324
  exponent: 9.100609025521663
metrics:
  steady:
    speed: 0.3000020697332607
    power_abs: 0.11058744817003234
    power_net: 0.04961474172140267
    te_abs: 2.712803981804484
    te_net: 6.046631693012455
    strouhal: 0.376736769651726
    t_steady: 15.86352831099093
    joint_power_peak: 0.06704765909500147
    tail_amplitude: 0.1629931538953931
    turn_rate: -2.27151391132584e-05
    converged: true
    cycles: 11
    frequency: 0.6934144652030992
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.30_r01'
  seed: 4001
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.712803981804484
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 64.7
