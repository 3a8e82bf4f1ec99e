gait:
  gait: spline
  period: 1.846346344147176
  ramp_time: 1.0
  wavelength: 1.5158654050632998
  offset: 0.0
  nodes:
  - 0.07808810173472804
  - 1.3968280368418248e-05
  - 0.0026149572963819903
  - 0.04000230844510502
  - 0.488885047936427
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.2000000056330169
    power_abs: 0.02932122229651568
    power_net: 0.013326494044077236
    te_abs: 6.820998238425532
    te_net: 15.007698571846355
    strouhal: 0.3564102031141328
    t_steady: 24.002502473913285
    joint_power_peak: 0.024433973822253336
    tail_amplitude: 0.13161133881415069
    turn_rate: 3.681457343424879e-07
    converged: true
    cycles: 13
    frequency: 0.5416101931091906
provenance:
  command: 'swimmer study efficiency --work absolute --out out/studies --no-progress  # run efficiency/absolute_v0.20'
  seed: 1001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 6.82099823842553
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.2
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 328.67
