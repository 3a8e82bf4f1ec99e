gait:
  gait: spline
  period: 1.000008963698694
  ramp_time: 1.0
  wavelength: 1.2114773626034316
  offset: 0.0
  nodes:
  - 0.1695159641979211
  - 0.012607356157932634
  - 0.051542667237994874
  - 0.24256062676777662
  - 0.3933955712674139
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.6000026462923462
    power_abs: 1.0536519766105652
    power_net: 0.5164953379483134
    te_abs: 0.5694505013149234
    te_net: 1.1616806623574782
    strouhal: 0.3976506140682643
    t_steady: 9.000080673288245
    joint_power_peak: 0.6308014174465347
    tail_amplitude: 0.23859355940234153
    turn_rate: -3.464648664724298e-05
    converged: true
    cycles: 9
    frequency: 0.9999910363816532
provenance:
  command: 'swimmer study efficiency --work absolute --out out/studies --no-progress  # run efficiency/absolute_v0.60'
  seed: 5001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.569450501314925
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.6
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 151.95
