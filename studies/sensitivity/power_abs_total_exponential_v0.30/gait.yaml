gait:
  gait: exponential
  period: 1.298968857345113
  ramp_time: 1.0
  wavelength: 0.43510405424919335
  offset: 0.0
  amplitude: 0.08427140797784319
  exponent: 2.757953191999419
metrics:
  steady:
    speed: 0.3002930696634347
    power_abs: 0.7324844055271945
    power_net: 0.01553784396081186
    te_abs: 0.40996513700152204
    te_net: 19.32655974798091
    strouhal: 0.341368158159057
    t_steady: .nan
    joint_power_peak: 0.3598867117051513
    tail_amplitude: 0.13315793678764026
    turn_rate: -1.0302353061702638e-11
    converged: true
    cycles: 9.0
    status: limit_cycle
    residual: 2.0605720810325132e-11
    power_abs_total: 0.018310379474786365
    frequency: 0.7698413971554652
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/power_abs_total_exponential_v0.30'
  seed: 1
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 16.400155446092324
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 45.65
