gait:
  gait: exponential
  period: 1.0767447105653873
  ramp_time: 1.0
  wavelength: 0.9816263382425334
  offset: 0.0
  amplitude: 0.03348221864486952
  exponent: 3.2416110409802763
metrics:
  steady:
    speed: 0.7006822478691141
    power_abs: 1.4090232361181345
    power_net: 0.9647662429771157
    te_abs: 0.4972822519233231
    te_net: 0.7262715222154953
    strouhal: 0.34676516539783614
    t_steady: .nan
    joint_power_peak: 0.6030460304360302
    tail_amplitude: 0.2616190263983983
    turn_rate: -9.975682402138493e-11
    converged: true
    cycles: 6.75
    status: limit_cycle
    residual: 7.46937682631188e-10
    power_abs_total: 0.9647662429771157
    frequency: 0.9287252495300492
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/link_frame_exponential_v0.70'
  seed: 1001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 0.4972822519233231
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 43.79
