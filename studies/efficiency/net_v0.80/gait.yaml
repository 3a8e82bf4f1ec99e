gait:
  gait: spline
  period: 1.0000063607089253
  ramp_time: 1.0
  wavelength: 0.8007405346224694
  offset: 0.0
  nodes:
  - 0.3367127783347373
  - 0.21213398715534443
  - 0.40606914531838767
  - 0.5538460427730175
  - 0.20374533360183267
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.800009481759228
    power_abs: 6.501601946336289
    power_net: 1.2385916655297047
    te_abs: 0.12304805621175263
    te_net: 0.6459025230216533
    strouhal: 0.4192016846762359
    t_steady: 6.000038164253552
    joint_power_peak: 3.2100197259894423
    tail_amplitude: 0.33536745567163095
    turn_rate: -0.0004419971895362959
    converged: true
    cycles: 6
    frequency: 0.9999936393315331
provenance:
  command: 'swimmer study efficiency --work net --out out/studies --no-progress  # run efficiency/net_v0.80'
  seed: 17001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.6459025230216532
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.8
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 262.61
