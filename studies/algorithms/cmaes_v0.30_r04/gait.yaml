gait:
  gait: exponential
  period: 1.443120108768873
  ramp_time: 1.0
  wavelength: 1.2813966217744865
  offset: 0.0
  amplitude: 0.0001485887708518007
  exponent: 9.092280888059012
metrics:
  steady:
    speed: 0.300015041640596
    power_abs: 0.11064062782770913
    power_net: 0.04969772603563578
    te_abs: 2.7116173103047
    te_net: 6.036796158952425
    strouhal: 0.37686253666182057
    t_steady: 15.874321196457602
    joint_power_peak: 0.06704390393670745
    tail_amplitude: 0.16316555198463675
    turn_rate: -2.2492844927342644e-05
    converged: true
    cycles: 11
    frequency: 0.6929430155699936
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.30_r04'
  seed: 4004
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.7116173103047
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 117.67
