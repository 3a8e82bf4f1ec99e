gait:
  gait: spline
  period: 1.2547435499273594
  ramp_time: 1.0
  wavelength: 2.9855372878662174
  offset: 0.0
  nodes:
  - 0.9407118477496498
  - 0.7807980885579724
  - 0.7119082556834614
  - 0.6322125325184479
  - 0.41838917336904363
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.800114793156808
    power_abs: 26.132935401922325
    power_net: 21.543064371605755
    te_abs: 0.030617103698880762
    te_net: 0.0371402498435356
    strouhal: 0.5747315484718125
    t_steady: .nan
    joint_power_peak: 7.869062128138247
    tail_amplitude: 0.5769953447256605
    turn_rate: -2.0114408121314856e-10
    converged: true
    cycles: 4.25
    status: limit_cycle
    residual: 1.0213167554668496e-09
    frequency: 0.7969756051409014
problem: null
provenance:
  command: 'swimmer study efficiency --work absolute --budget efficiency=100x300 --robot config/robots/eel12.yaml
    --out studies_eel12 --no-progress  # run efficiency/absolute_v0.80'
  seed: 7001
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.0306171036988808
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 67.85
