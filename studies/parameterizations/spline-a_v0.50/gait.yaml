gait:
  gait: spline
  period: 1.0000433577839458
  ramp_time: 1.0
  wavelength: 1.2794123624669336
  offset: 0.0
  nodes:
  - 0.1313895942817992
  - 0.003913110512538769
  - 0.022990343264834453
  - 0.1458133356354238
  - 0.4871117359872372
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.5000001976576756
    power_abs: 0.5348332428078553
    power_net: 0.25605460747818926
    te_abs: 0.9348712040274321
    te_net: 1.952709238791048
    strouhal: 0.38555036897154593
    t_steady: 10.000433577839459
    joint_power_peak: 0.3043504458810822
    tail_amplitude: 0.19278361900086594
    turn_rate: -3.107075741448914e-05
    converged: true
    cycles: 10
    frequency: 0.9999566440958702
provenance:
  command: 'swimmer study parameterizations --out studies  # run parameterizations/spline-a_v0.50'
  seed: 10001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.9348712040274305
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.5
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 180.71
