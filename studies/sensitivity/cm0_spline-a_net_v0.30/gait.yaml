gait:
  gait: spline
  period: 1.832146154577336
  ramp_time: 1.0
  wavelength: 0.606364123929707
  offset: 0.0
  nodes:
  - 0.051892390488896954
  - 0.2508357945629737
  - 0.4019760115333119
  - 0.694009164542523
  - 0.8318002846255622
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.30130303997886165
    power_abs: 0.7673981674146175
    power_net: 0.009400968277951973
    te_abs: 0.39262934519893194
    te_net: 32.05021345359771
    strouhal: 0.41640779893993657
    t_steady: .nan
    joint_power_peak: 0.29782058231734837
    tail_amplitude: 0.22987009946149187
    turn_rate: -3.152176237364574e-10
    converged: true
    cycles: 6.75
    status: limit_cycle
    residual: 8.667532776535866e-10
    power_abs_total: 0.06966935193931262
    frequency: 0.5458079845331407
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/cm0_spline-a_net_v0.30'
  seed: 4001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 32.05021345359755
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.3
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 63.48
