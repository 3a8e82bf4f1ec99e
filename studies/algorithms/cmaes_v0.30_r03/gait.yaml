gait:
  gait: exponential
  period: 1.4352171261977755
  ramp_time: 1.0
  wavelength: 1.280241865525153
  offset: 0.0
  amplitude: 0.0001370632934230457
  exponent: 9.181554927050758
metrics:
  steady:
    speed: 0.3000022419314272
    power_abs: 0.11037827895232062
    power_net: 0.04943402300860693
    te_abs: 2.717946363894813
    te_net: 6.068740184855964
    strouhal: 0.37628936121894135
    t_steady: 15.78738838817553
    joint_power_peak: 0.0672827624779815
    tail_amplitude: 0.1620182914588502
    turn_rate: -2.336673573545896e-05
    converged: true
    cycles: 11
    frequency: 0.6967586867146944
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.30_r03'
  seed: 4003
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.717946363894813
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 78.57
