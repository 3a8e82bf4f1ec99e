gait:
  gait: exponential
  period: 1.0000000000000002
  ramp_time: 1.0
  wavelength: 1.4922749295434437
  offset: 0.0
  amplitude: 0.04083601022058327
  exponent: 2.716535452838814
metrics:
  steady:
    speed: 0.6999999999148886
    power_abs: 2.6382120254771344
    power_net: 1.471421442758602
    te_abs: 0.26533121415375627
    te_net: 0.4757304600662456
    strouhal: 0.48838381011124343
    t_steady: 7.000000000000002
    joint_power_peak: 1.02227720137476
    tail_amplitude: 0.3418686670363034
    turn_rate: 0.00019137254766937723
    converged: true
    cycles: 7
    frequency: 0.9999999999999998
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.70_r03'
  seed: 5003
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2653312140813168
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 58.07
