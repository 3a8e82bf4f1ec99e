gait:
  gait: exponential
  period: 1.5198480233136866
  ramp_time: 1.0
  wavelength: 1.3601390897938395
  offset: 0.0
  amplitude: 0.00034535590145461694
  exponent: 8.103703699110502
metrics:
  steady:
    speed: 0.3001466615063342
    power_abs: 0.11086307679882416
    power_net: 0.05028241591286162
    te_abs: 2.7073636252310616
    te_net: 5.9692171916815235
    strouhal: 0.3755770800362313
    t_steady: .nan
    joint_power_peak: 0.0612993884827651
    tail_amplitude: 0.17132974214167157
    turn_rate: -1.018271031837925e-09
    converged: true
    cycles: 6.5
    status: limit_cycle
    residual: 5.249604046341582e-09
    power_abs_total: 0.07815804505264103
    frequency: 0.6579605228026187
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.30_r03'
  seed: 3
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.7073636252310616
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 29.0
