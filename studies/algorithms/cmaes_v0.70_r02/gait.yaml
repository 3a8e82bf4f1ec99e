gait:
  gait: exponential
  period: 1.9215107249504482
  ramp_time: 1.0
  wavelength: 1.0923500884990627
  offset: 0.0
  amplitude: 0.48612778071925783
  exponent: 4.135227787841254
metrics:
  steady:
    speed: 0.8042126565456131
    power_abs: 3135.498389477162
    power_net: 2547.2614689804027
    te_abs: 0.00025648638801556325
    te_net: 0.0003157165710465981
    strouhal: 0.45162686681397396
    t_steady: 5.764532174851345
    joint_power_peak: 4700.262339594166
    tail_amplitude: 0.697900462678297
    turn_rate: 2.6716849399834134e-13
    converged: true
    cycles: 3
    frequency: 0.5204238451626586
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.70_r02'
  seed: 5002
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.00025648638801556325
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 86.25
