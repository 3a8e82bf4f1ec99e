gait:
  gait: spline
  period: 1.1179693209752528
  ramp_time: 1.0
  wavelength: 2.995415430446178
  offset: 0.0
  nodes:
  - 0.9118639011183174
  - 0.7905253727339316
  - 0.7024608871535865
  - 0.6383507227598025
  - 0.414612706020011
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.9000023154789686
    power_abs: 37.14968385215365
    power_net: 30.453265875751487
    te_abs: 0.02422637885858599
    te_net: 0.02955355655944929
    strouhal: 0.5638144181549822
    t_steady: .nan
    joint_power_peak: 11.03109694011728
    tail_amplitude: 0.5672959595081308
    turn_rate: -1.62440190243172e-10
    converged: true
    cycles: 4.25
    status: limit_cycle
    residual: 7.334489731984378e-10
    frequency: 0.8944789282121417
problem: null
provenance:
  command: 'swimmer study efficiency --work absolute --budget efficiency=100x300 --robot config/robots/eel12.yaml
    --out studies_eel12 --no-progress  # run efficiency/absolute_v0.90'
  seed: 8001
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.02422637885858598
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.9
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 47.21
