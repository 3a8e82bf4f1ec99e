gait:
  gait: exponential
  period: 1.0000000000000566
  ramp_time: 1.0
  wavelength: 1.493333333329476
  offset: 0.0
  amplitude: 0.040739128634682154
  exponent: 2.702339791784895
metrics:
  steady:
    speed: 0.6999999999079292
    power_abs: 2.5871440689921106
    power_net: 1.4241444961560465
    te_abs: 0.27056861977564023
    te_net: 0.49152315779565997
    strouhal: 0.48242505108640404
    t_steady: .nan
    joint_power_peak: 1.0048431593514036
    tail_amplitude: 0.33769753571608463
    turn_rate: 1.8438841235117808e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 3.9727082265355294e-08
    power_abs_total: 1.4516553581702358
    frequency: 0.9999999999999434
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.70_r07'
  seed: 5007
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2705686196908699
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 14.45
