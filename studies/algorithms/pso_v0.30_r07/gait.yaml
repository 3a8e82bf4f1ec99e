gait:
  gait: exponential
  period: 1.3729418290002837
  ramp_time: 1.0
  wavelength: 1.3848082423022514
  offset: 0.0
  amplitude: 6.969045503928318e-05
  exponent: 9.903320497235352
metrics:
  steady:
    speed: 0.3001083568961524
    power_abs: 0.10709261399423324
    power_net: 0.04851911645690792
    te_abs: 2.8023254424652735
    te_net: 6.185363189016283
    strouhal: 0.37028350877279775
    t_steady: 16.475301948003406
    joint_power_peak: 0.0677962076579052
    tail_amplitude: 0.1525684015665223
    turn_rate: -8.027073820591653e-06
    converged: true
    cycles: 12
    frequency: 0.7283629785889445
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/pso_v0.30_r07'
  seed: 7
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.8023254424652735
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 562.91
