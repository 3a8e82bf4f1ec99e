gait:
  gait: spline
  period: 1.00000027893202
  ramp_time: 1.0
  wavelength: 2.215432355515756
  offset: 0.0
  nodes:
  - 1.1584052006695933
  - 1.1491975433659587
  - 0.6690925213007616
  - 0.36809906905100426
  - 0.15158238215106853
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 1.0000001061844457
    power_abs: 180.48255825099804
    power_net: 167.2503773307241
    te_abs: 0.005540702192362213
    te_net: 0.0059790603892452
    strouhal: 0.9241619936945004
    t_steady: 3.00000083679606
    joint_power_peak: 231.9615562397493
    tail_amplitude: 0.9241623496045284
    turn_rate: 2.2945140661336116e-05
    converged: true
    cycles: 3
    frequency: 0.9999997210680579
provenance:
  command: 'swimmer study efficiency --work net --out out/studies --no-progress  # run efficiency/net_v1.00'
  seed: 19001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.005979060389245201
  objective: efficiency
  parameterization: spline-a
  desired_speed: 1.0
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 124.33
