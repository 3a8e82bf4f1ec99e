gait:
  gait: spline
  period: 1.0000022102611381
  ramp_time: 1.0
  wavelength: 1.1199144040904574
  offset: 0.0
  nodes:
  - 0.323824769143375
  - 0.10905602383573675
  - 0.2861449712455522
  - 0.4709653673901606
  - 0.1406326335488429
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.9000029540457929
    power_abs: 6.457987662323986
    power_net: 3.6956494642743567
    te_abs: 0.1393627552583332
    te_net: 0.2435303896503369
    strouhal: 0.4712538027563753
    t_steady: .nan
    joint_power_peak: 2.680092920744139
    tail_amplitude: 0.4241307520236979
    turn_rate: 4.220270005674939e-08
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 2.1804698094521566e-07
    power_abs_total: 3.9257567792271506
    frequency: 0.9999977897437471
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/absolute_v0.90'
  seed: 8001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.1393627552583355
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.9
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 88.83
