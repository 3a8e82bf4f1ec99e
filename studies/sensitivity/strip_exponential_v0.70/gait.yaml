gait:
  gait: exponential
  period: 1.0003803460944614
  ramp_time: 1.0
  wavelength: 1.4421182346646733
  offset: 0.0
  amplitude: 0.03586531812275447
  exponent: 2.87982280089651
metrics:
  steady:
    speed: 0.7000248675899251
    power_abs: 2.4246497040604105
    power_net: 1.356576700270687
    te_abs: 0.28871175346180394
    te_net: 0.5160230655961026
    strouhal: 0.47379092352289126
    t_steady: .nan
    joint_power_peak: 0.950959939995525
    tail_amplitude: 0.3317915761548198
    turn_rate: 3.435306428693953e-10
    converged: true
    cycles: 5.75
    status: limit_cycle
    residual: 2.3156311568940327e-09
    power_abs_total: 1.3662790814148598
    frequency: 0.9996197985136891
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/strip_exponential_v0.70'
  seed: 1001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 0.28871175346180394
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 65.52
