gait:
  gait: spline
  period: 1.237104921733613
  ramp_time: 1.0
  wavelength: 1.4774873894403804
  offset: 0.0
  nodes:
  - 0.07555697825609053
  - 5.4241904424012975e-05
  - 0.0035442752484802454
  - 0.03961390673516489
  - 0.4965445064316269
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.3000003880794426
    power_abs: 0.09933367858027954
    power_net: 0.045407165039706876
    te_abs: 3.0201276381503193
    te_net: 6.606895361494237
    strouhal: 0.3579346156785335
    t_steady: 16.082363982536968
    joint_power_peak: 0.08256408924111294
    tail_amplitude: 0.1328409742570381
    turn_rate: -2.3114766253520913e-06
    converged: true
    cycles: 13
    frequency: 0.8083388744413474
provenance:
  command: 'swimmer study efficiency --work absolute --out out/studies --no-progress  # run efficiency/absolute_v0.30'
  seed: 2001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 3.020127638150323
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 217.43
