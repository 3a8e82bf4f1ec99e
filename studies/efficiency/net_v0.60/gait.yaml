gait:
  gait: spline
  period: 1.0000130981660635
  ramp_time: 1.0
  wavelength: 0.6814109299208583
  offset: 0.0
  nodes:
  - 0.23349841284028425
  - 0.2997154101283257
  - 0.42689919691591194
  - 0.6536113790075574
  - 0.712194727266937
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.6000014298879076
    power_abs: 6.177560897729009
    power_net: 0.09463120797486727
    te_abs: 0.09712594336520095
    te_net: 6.340418163606869
    strouhal: 0.41973441632325204
    t_steady: 7.000091687162445
    joint_power_peak: 2.3551428259847405
    tail_amplitude: 0.25184454862563127
    turn_rate: -4.857480574373859e-06
    converged: true
    cycles: 7
    frequency: 0.9999869020054961
provenance:
  command: 'swimmer study efficiency --work net --out out/studies --no-progress  # run efficiency/net_v0.60'
  seed: 15001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 6.340418163606867
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.6
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 196.82
