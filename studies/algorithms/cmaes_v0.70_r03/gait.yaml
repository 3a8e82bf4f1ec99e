gait:
  gait: exponential
  period: 1.0000000000000475
  ramp_time: 1.0
  wavelength: 1.4933333333057561
  offset: 0.0
  amplitude: 0.04073912864157049
  exponent: 2.7023397915365592
metrics:
  steady:
    speed: 0.6999999999118224
    power_abs: 2.5871440690730836
    power_net: 1.424144496083293
    te_abs: 0.27056861976867674
    te_net: 0.4915231578235036
    strouhal: 0.48242505107562095
    t_steady: .nan
    joint_power_peak: 1.0048431594123057
    tail_amplitude: 0.3376975357104116
    turn_rate: 1.8438496198618604e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 3.972705091961022e-08
    power_abs_total: 1.4516553581084335
    frequency: 0.9999999999999525
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.70_r03'
  seed: 5003
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2705686196909239
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 14.29
