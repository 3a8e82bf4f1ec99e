gait:
  gait: exponential
  period: 1.0000639816188324
  ramp_time: 1.0
  wavelength: 1.4791907103824173
  offset: 0.0
  amplitude: 0.04254355330073774
  exponent: 2.655174814724036
metrics:
  steady:
    speed: 0.700012929817563
    power_abs: 2.641646151300102
    power_net: 1.429620522896178
    te_abs: 0.2649911796373816
    te_net: 0.4896494689370092
    strouhal: 0.48432117639357475
    t_steady: 7.0004478713318266
    joint_power_peak: 1.0347902703155472
    tail_amplitude: 0.33905277741765
    turn_rate: 0.00019482776004402098
    converged: true
    cycles: 7
    frequency: 0.9999360224745533
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/pso_v0.70_r06'
  seed: 1006
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2649911796373816
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 68.05
