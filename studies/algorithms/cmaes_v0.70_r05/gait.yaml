gait:
  gait: exponential
  period: 1.0000000000000004
  ramp_time: 1.0
  wavelength: 1.4922749258475756
  offset: 0.0
  amplitude: 0.040836010759097076
  exponent: 2.716535432349836
metrics:
  steady:
    speed: 0.6999999999150487
    power_abs: 2.638212025480446
    power_net: 1.4714214284368232
    te_abs: 0.2653312141534839
    te_net: 0.4757304646967793
    strouhal: 0.4883838086934262
    t_steady: 7.0000000000000036
    joint_power_peak: 1.0222772050171853
    tail_amplitude: 0.34186866604390964
    turn_rate: 0.00019137254959411535
    converged: true
    cycles: 7
    frequency: 0.9999999999999996
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.70_r05'
  seed: 5005
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2653312140813167
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 57.14
