gait:
  gait: exponential
  period: 1.0003073238728095
  ramp_time: 1.0
  wavelength: 1.493596748708502
  offset: 0.0
  amplitude: 0.0416632256456309
  exponent: 2.6829452741800313
metrics:
  steady:
    speed: 0.7000122877155189
    power_abs: 2.641355645227638
    power_net: 1.459711775210844
    te_abs: 0.2650200812527047
    te_net: 0.4795551420515243
    strouhal: 0.48647822034757077
    t_steady: 7.002151267109666
    joint_power_peak: 1.0255761021443464
    tail_amplitude: 0.3406453882458694
    turn_rate: 0.00019841803473934948
    converged: true
    cycles: 7
    frequency: 0.999692770546136
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/pso_v0.70_r07'
  seed: 1007
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2650200812527047
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 63.03
