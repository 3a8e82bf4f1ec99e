gait:
  gait: exponential
  period: 1.8888888888888888
  ramp_time: 1.0
  wavelength: 1.622222222222222
  offset: 0.0
  amplitude: 0.007936507936507936
  exponent: 4.409448818897638
metrics:
  steady:
    speed: 0.3014475466135497
    power_abs: 0.14737483928523967
    power_net: 0.07216588020057368
    te_abs: 2.045447839506083
    te_net: 4.177147784738769
    strouhal: 0.40352539450778335
    t_steady: .nan
    joint_power_peak: 0.060360280885582714
    tail_amplitude: 0.22976773143342366
    turn_rate: 1.2687727136702558e-07
    converged: true
    cycles: 4.5
    status: limit_cycle
    residual: 5.797595246519338e-07
    power_abs_total: 0.09420930706032057
    frequency: 0.5294117647058824
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/ga_v0.30_r05'
  seed: 2005
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.045447839506083
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 13.59
