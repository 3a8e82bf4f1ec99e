gait:
  gait: exponential
  period: 1.523476288803488
  ramp_time: 1.0
  wavelength: 1.5050499257173326
  offset: 0.0
  amplitude: 0.0005765182000651043
  exponent: 7.453066760289979
metrics:
  steady:
    speed: 0.30119435903800235
    power_abs: 0.11884937044338882
    power_net: 0.053839827449888585
    te_abs: 2.5342528775233975
    te_net: 5.594266796607752
    strouhal: 0.37718990308333433
    t_steady: 16.758239176838373
    joint_power_peak: 0.06060609933962977
    tail_amplitude: 0.17307828844384193
    turn_rate: 1.0588953944051845e-05
    converged: true
    cycles: 11
    frequency: 0.6563935437323956
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/pso_v0.30_r04'
  seed: 4
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.5342528775233975
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 101.03
