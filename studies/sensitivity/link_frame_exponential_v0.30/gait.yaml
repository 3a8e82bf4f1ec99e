gait:
  gait: exponential
  period: 2.139664218632161
  ramp_time: 1.0
  wavelength: 0.9665239712849542
  offset: 0.0
  amplitude: 0.007351911860303649
  exponent: 4.865427646142286
metrics:
  steady:
    speed: 0.300017244060654
    power_abs: 0.10742048802077625
    power_net: 0.07455548807186733
    te_abs: 2.792923860135764
    te_net: 4.024079941257364
    strouhal: 0.3306944276128661
    t_steady: .nan
    joint_power_peak: 0.05197166079945712
    tail_amplitude: 0.21228471168609253
    turn_rate: -9.02713190234852e-12
    converged: true
    cycles: 7.0
    status: limit_cycle
    residual: 6.35688072048994e-10
    power_abs_total: 0.07455548807186733
    frequency: 0.46736305224530855
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/link_frame_exponential_v0.30'
  seed: 1
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 2.792923860135764
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 37.69
