gait:
  gait: exponential
  period: 1.0000000000000002
  ramp_time: 1.0
  wavelength: 1.4922749149132015
  offset: 0.0
  amplitude: 0.04083601235213527
  exponent: 2.7165353717366294
metrics:
  steady:
    speed: 0.6999999999151004
    power_abs: 2.6382120254815358
    power_net: 1.4714213860592793
    te_abs: 0.2653312141533939
    te_net: 0.4757304783980484
    strouhal: 0.48838380449835367
    t_steady: 7.000000000000002
    joint_power_peak: 1.022277215789935
    tail_amplitude: 0.34186866310738406
    turn_rate: 0.00019137255528670066
    converged: true
    cycles: 7
    frequency: 0.9999999999999998
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.70_r04'
  seed: 5004
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2653312140813146
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 65.01
