gait:
  gait: exponential
  period: 1.0000000000000002
  ramp_time: 1.0
  wavelength: 1.4922749246782443
  offset: 0.0
  amplitude: 0.040836010929430386
  exponent: 2.7165354258685643
metrics:
  steady:
    speed: 0.6999999999150006
    power_abs: 2.6382120254794486
    power_net: 1.4714214239042758
    te_abs: 0.265331214153566
    te_net: 0.47573046616218057
    strouhal: 0.48838380824476496
    t_steady: 7.000000000000002
    joint_power_peak: 1.0222772061687662
    tail_amplitude: 0.3418686657298232
    turn_rate: 0.00019137255020243432
    converged: true
    cycles: 7
    frequency: 0.9999999999999998
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.70_r01'
  seed: 5001
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2653312140813171
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 53.97
