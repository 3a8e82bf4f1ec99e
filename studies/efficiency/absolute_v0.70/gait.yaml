gait:
  gait: spline
  period: 1.0000072585863842
  ramp_time: 1.0
  wavelength: 1.1788863393617994
  offset: 0.0
  nodes:
  - 0.23001634018365863
  - 0.02250567158545253
  - 0.11421848505059184
  - 0.3217734389308113
  - 0.3122613779834705
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.7000045844929955
    power_abs: 1.9570674932389933
    power_net: 0.9911376142871823
    te_abs: 0.35768034925278497
    te_net: 0.7062637664058717
    strouhal: 0.41367030458939213
    t_steady: .nan
    joint_power_peak: 1.1082595209098198
    tail_amplitude: 0.2895732115581023
    turn_rate: 3.976753090997081e-08
    converged: true
    cycles: 5.3125
    status: limit_cycle
    residual: 7.32818772113178e-08
    power_abs_total: 1.1722196052178278
    frequency: 0.9999927414663026
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/absolute_v0.70'
  seed: 6001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.3576803492527928
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 58.96
