gait:
  gait: exponential
  period: 1.4567462740603598
  ramp_time: 1.0
  wavelength: 1.2500712707698372
  offset: 0.0
  amplitude: 0.00016233416364699234
  exponent: 9.008403399794355
metrics:
  steady:
    speed: 0.300007430522986
    power_abs: 0.11093448478121638
    power_net: 0.04968831321947584
    te_abs: 2.7043658346154213
    te_net: 6.037786575644815
    strouhal: 0.3781067562590915
    t_steady: 16.02420901466396
    joint_power_peak: 0.06687510902451367
    tail_amplitude: 0.16524577528697793
    turn_rate: -2.563966196679802e-05
    converged: true
    cycles: 11
    frequency: 0.6864613404589118
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.30_r06'
  seed: 4006
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.7043658346154213
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 66.53
