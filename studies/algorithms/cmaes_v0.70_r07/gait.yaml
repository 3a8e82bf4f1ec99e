gait:
  gait: exponential
  period: 1.0000000000000002
  ramp_time: 1.0
  wavelength: 1.4922749245486515
  offset: 0.0
  amplitude: 0.04083601094831077
  exponent: 2.716535425150364
metrics:
  steady:
    speed: 0.6999999999150242
    power_abs: 2.6382120254799393
    power_net: 1.4714214234025567
    te_abs: 0.26533121415352556
    te_net: 0.47573046632440913
    strouhal: 0.4883838081950963
    t_steady: 7.000000000000002
    joint_power_peak: 1.0222772062965966
    tail_amplitude: 0.34186866569506663
    turn_rate: 0.00019137255026990813
    converged: true
    cycles: 7
    frequency: 0.9999999999999998
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.70_r07'
  seed: 5007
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
  compute_seconds: 53.48
