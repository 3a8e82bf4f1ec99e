gait:
  gait: spline
  period: 1.000000848987196
  ramp_time: 1.0
  wavelength: 1.1207839483397137
  offset: 0.0
  nodes:
  - 0.3258619879989805
  - 0.1096091196507277
  - 0.2872524312719825
  - 0.473964307762274
  - 0.1439584003569613
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.9000034698240841
    power_abs: 6.535255788398874
    power_net: 3.755147728113736
    te_abs: 0.13771511000713
    te_net: 0.239671921050139
    strouhal: 0.47459299042861136
    t_steady: 6.000005093923177
    joint_power_peak: 2.701115487805926
    tail_amplitude: 0.4271357007723716
    turn_rate: 0.00014345731502408868
    converged: true
    cycles: 6
    frequency: 0.9999991510135247
provenance:
  command: 'swimmer study efficiency --work absolute --out out/studies --no-progress  # run efficiency/absolute_v0.90'
  seed: 8001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.13771511000713
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.9
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 83.67
