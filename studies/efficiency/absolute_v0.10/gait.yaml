gait:
  gait: spline
  period: 3.6452047096915163
  ramp_time: 1.0
  wavelength: 1.421957075668313
  offset: 0.0
  nodes:
  - 0.08011769650439386
  - 9.498383396040785e-06
  - 0.013198337612727026
  - 0.028205648921959967
  - 0.5124024173921436
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.09999997028446726
    power_abs: 0.003677213392906873
    power_net: 0.0015305095671134079
    te_abs: 27.194497463041248
    te_net: 65.33769695609975
    strouhal: 0.3528384060974419
    t_steady: 47.38766122598971
    joint_power_peak: 0.0028376363383671352
    tail_amplitude: 0.12861678374747046
    turn_rate: -3.0285413455502307e-06
    converged: true
    cycles: 13
    frequency: 0.2743330154658522
provenance:
  command: 'swimmer study efficiency --work absolute --out out/studies --no-progress  # run efficiency/absolute_v0.10'
  seed: 1
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 27.194488632912375
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.1
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 246.87
