gait:
  gait: spline
  period: 1.7554078713301062
  ramp_time: 1.0
  wavelength: 0.5995819041279885
  offset: 0.0
  nodes:
  - 0.03747409168526261
  - 0.18569389182171975
  - 0.33666483168220424
  - 0.5870462232355079
  - 0.8219478624342389
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.3003454444545141
    power_abs: 0.6627368367476764
    power_net: 0.012745944041532432
    te_abs: 0.45318960377762213
    te_net: 23.564001495365414
    strouhal: 0.3863941018994574
    t_steady: .nan
    joint_power_peak: 0.2659606012489198
    tail_amplitude: 0.20371808217775284
    turn_rate: -2.925578882394676e-09
    converged: true
    cycles: 6.0
    status: limit_cycle
    residual: 8.890153339806358e-09
    power_abs_total: 0.048033691403455425
    frequency: 0.5696681758879666
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/strip_spline-a_net_v0.30'
  seed: 4001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 23.564001495365453
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.3
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 39.89
