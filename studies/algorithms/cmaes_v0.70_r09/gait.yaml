gait:
  gait: exponential
  period: 1.0000000000000002
  ramp_time: 1.0
  wavelength: 1.4922749213778401
  offset: 0.0
  amplitude: 0.040836011410260414
  exponent: 2.7165354075735406
metrics:
  steady:
    speed: 0.6999999999150098
    power_abs: 2.63821202547964
    power_net: 1.4714214111131745
    te_abs: 0.2653312141535502
    te_net: 0.4757304702977231
    strouhal: 0.48838380697854555
    t_steady: 7.000000000000002
    joint_power_peak: 1.0222772094203074
    tail_amplitude: 0.3418686648434741
    turn_rate: 0.00019137255192094854
    converged: true
    cycles: 7
    frequency: 0.9999999999999998
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.70_r09'
  seed: 5009
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.265331214081317
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 63.28
