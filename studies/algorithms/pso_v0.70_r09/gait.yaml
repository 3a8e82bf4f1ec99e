gait:
  gait: exponential
  period: 1.0000001756197263
  ramp_time: 1.0
  wavelength: 1.4792144546406323
  offset: 0.0
  amplitude: 0.04168671752890323
  exponent: 2.689526082110508
metrics:
  steady:
    speed: 0.7000172678923633
    power_abs: 2.639571617108892
    power_net: 1.4445163511494683
    te_abs: 0.26520108920518254
    te_net: 0.48460321500364273
    strouhal: 0.4864715042047274
    t_steady: 7.000001229338084
    joint_power_peak: 1.0309099911173683
    tail_amplitude: 0.3405385130861516
    turn_rate: 0.00018806029379973594
    converged: true
    cycles: 7
    frequency: 0.9999998243803045
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/pso_v0.70_r09'
  seed: 1009
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.26520108920518254
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 88.04
