gait:
  gait: spline
  period: 1.0000120415992089
  ramp_time: 1.0
  wavelength: 1.1487632761640874
  offset: 0.0
  nodes:
  - 0.21209310908519183
  - 0.03081113796019017
  - 0.11061055517898544
  - 0.331462119191467
  - 0.3018677922088038
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.700002017241903
    power_abs: 1.9823966772188817
    power_net: 0.986772624836742
    te_abs: 0.3531089540686382
    te_net: 0.7093853230451299
    strouhal: 0.4129569755628079
    t_steady: 8.000096332793671
    joint_power_peak: 1.1218605627009028
    tail_amplitude: 0.28907419680178503
    turn_rate: -3.72553830086992e-05
    converged: true
    cycles: 8
    frequency: 0.9999879585457895
provenance:
  command: 'swimmer study efficiency --work absolute --out out/studies --no-progress  # run efficiency/absolute_v0.70'
  seed: 6001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.35310895406863824
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 141.9
