gait:
  gait: exponential
  period: 2.333333333333333
  ramp_time: 1.0
  wavelength: 1.4444444444444442
  offset: 0.0
  amplitude: 0.06349206349206349
  exponent: 2.047244094488189
metrics:
  steady:
    speed: 0.30173738459667676
    power_abs: 0.23010898183670814
    power_net: 0.1020613442300748
    te_abs: 1.3112803428542315
    te_net: 2.9564316134860653
    strouhal: 0.4600495920287878
    t_steady: .nan
    joint_power_peak: 0.09240761699230311
    tail_amplitude: 0.32389970826158065
    turn_rate: 2.3004639313647738e-08
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 1.5595723146497693e-07
    power_abs_total: 0.1089973442609994
    frequency: 0.4285714285714286
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/ga_v0.30_r04'
  seed: 2004
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 1.3112803428542315
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 19.65
