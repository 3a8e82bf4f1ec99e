gait:
  gait: exponential
  period: 1.0
  ramp_time: 1.0
  wavelength: 1.4922749228224295
  offset: 0.0
  amplitude: 0.040836011199802555
  exponent: 2.716535415581376
metrics:
  steady:
    speed: 0.6999999999150271
    power_abs: 2.638212025480008
    power_net: 1.4714214167123179
    te_abs: 0.26533121415351973
    te_net: 0.475730468487456
    strouhal: 0.48838380753281174
    t_steady: 7.0
    joint_power_peak: 1.02227720799726
    tail_amplitude: 0.34186866523146886
    turn_rate: 0.00019137255116974394
    converged: true
    cycles: 7
    frequency: 1.0
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.70_r06'
  seed: 5006
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.26533121408131594
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 95.9
