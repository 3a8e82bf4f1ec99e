gait:
  gait: exponential
  period: 1.614523148705594
  ramp_time: 1.0
  wavelength: 1.2872067200622745
  offset: 0.0
  amplitude: 0.0013237623908014884
  exponent: 6.517332432193931
metrics:
  steady:
    speed: 0.30227629201118184
    power_abs: 0.1215026770312872
    power_net: 0.05083208958957963
    te_abs: 2.487815901647542
    te_net: 5.946564354363021
    strouhal: 0.36782784394496393
    t_steady: .nan
    joint_power_peak: 0.057899846067023336
    tail_amplitude: 0.17951178436252313
    turn_rate: -3.391434910001586e-10
    converged: true
    cycles: 7.0
    status: limit_cycle
    residual: 1.4924038941167866e-09
    power_abs_total: 0.07497782441608285
    frequency: 0.6193779264185382
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/strip_exponential_v0.30'
  seed: 1
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 2.487815901647542
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 63.03
