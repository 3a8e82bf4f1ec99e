gait:
  gait: exponential
  period: 1.4441720206685245
  ramp_time: 1.0
  wavelength: 1.2490773723159805
  offset: 0.0
  amplitude: 0.0001447206034646023
  exponent: 9.133146467715022
metrics:
  steady:
    speed: 0.3000005458250196
    power_abs: 0.11055640707827048
    power_net: 0.04919223821904255
    te_abs: 2.7135518759453587
    te_net: 6.098534172996584
    strouhal: 0.3769430188360268
    t_steady: 15.885892227353766
    joint_power_peak: 0.06719800317395114
    tail_amplitude: 0.16331146548786776
    turn_rate: -2.708397813645508e-05
    converged: true
    cycles: 11
    frequency: 0.6924382869134164
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.30_r10'
  seed: 4010
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.7135518759453587
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 67.04
