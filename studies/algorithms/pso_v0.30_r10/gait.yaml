gait:
  gait: exponential
  period: 1.2951885971481614
  ramp_time: 1.0
  wavelength: 1.5565112731599287
  offset: 0.0
  amplitude: 5.821388085735843e-05
  exponent: 9.980867669720215
metrics:
  steady:
    speed: 0.30006560244630026
    power_abs: 0.10667342697767812
    power_net: 0.04409918575376813
    te_abs: 2.8129367448660885
    te_net: 6.80433430498568
    strouhal: 0.3565324754576604
    t_steady: 16.837451762926097
    joint_power_peak: 0.06662373528890246
    tail_amplitude: 0.13856333270524046
    turn_rate: 7.021680960536529e-06
    converged: true
    cycles: 13
    frequency: 0.7720883292223784
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/pso_v0.30_r10'
  seed: 10
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.8129367448660885
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 331.51
