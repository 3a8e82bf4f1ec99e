gait:
  gait: exponential
  period: 1.0000000000000002
  ramp_time: 1.0
  wavelength: 1.492274923914579
  offset: 0.0
  amplitude: 0.040836011040681734
  exponent: 2.7165354216355153
metrics:
  steady:
    speed: 0.6999999999149906
    power_abs: 2.63821202547925
    power_net: 1.471421420944454
    te_abs: 0.26533121415358213
    te_net: 0.4757304671191242
    strouhal: 0.4883838079517719
    t_steady: 7.000000000000002
    joint_power_peak: 1.0222772069210249
    tail_amplitude: 0.34186866552472317
    turn_rate: 0.00019137255059989417
    converged: true
    cycles: 7
    frequency: 0.9999999999999998
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.70_r10'
  seed: 5010
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.26533121408131627
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 64.48
