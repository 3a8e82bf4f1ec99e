gait:
  gait: exponential
  period: 1.818803171833264
  ramp_time: 1.0
  wavelength: 1.3025229441537496
  offset: 0.0
  amplitude: 0.0035315573241291847
  exponent: 5.509089262482535
metrics:
  steady:
    speed: 0.30014826752724616
    power_abs: 0.12035503475489702
    power_net: 0.05822431100092014
    te_abs: 2.493857179622755
    te_net: 5.155033393568243
    strouhal: 0.40067257884283014
    t_steady: .nan
    joint_power_peak: 0.05753463251658355
    tail_amplitude: 0.21873141633328586
    turn_rate: 1.8709382582547663e-11
    converged: true
    cycles: 7.0
    status: limit_cycle
    residual: 2.1822756400454882e-10
    power_abs_total: 0.06755469313899655
    frequency: 0.5498121047326134
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/cm0_exponential_v0.30'
  seed: 1
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 2.493857179622755
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 33.19
