gait:
  gait: exponential
  period: 1.0000002375180044
  ramp_time: 1.0
  wavelength: 1.476802674056622
  offset: 0.0
  amplitude: 0.04232002284918263
  exponent: 2.665315933647545
metrics:
  steady:
    speed: 0.7000121149152351
    power_abs: 2.640633070319211
    power_net: 1.430856558320034
    te_abs: 0.265092535113413
    te_net: 0.48922591914951835
    strouhal: 0.48483368430242946
    t_steady: 7.000001662626031
    joint_power_peak: 1.0344830116937556
    tail_amplitude: 0.33938953334179456
    turn_rate: 0.0001913007346468283
    converged: true
    cycles: 7
    frequency: 0.999999762482052
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/pso_v0.70_r08'
  seed: 1008
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.265092535113413
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 63.32
