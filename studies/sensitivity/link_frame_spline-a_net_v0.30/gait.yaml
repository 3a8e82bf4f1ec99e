gait:
  gait: spline
  period: 1.9338777528823932
  ramp_time: 1.0
  wavelength: 0.697300820617316
  offset: 0.0
  nodes:
  - 0.1202327380669595
  - 0.18306609555177072
  - 0.2956478086245245
  - 0.4354591505407408
  - 0.567300733013919
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.3004206173673367
    power_abs: 0.23914142035231153
    power_net: 0.05577853725450592
    te_abs: 1.2562466883601615
    te_net: 5.385953668820314
    strouhal: 0.291637285970875
    t_steady: .nan
    joint_power_peak: 0.10005124327599452
    tail_amplitude: 0.16943448212544243
    turn_rate: -8.297754331523396e-11
    converged: true
    cycles: 7.75
    status: limit_cycle
    residual: 6.38194374395791e-10
    power_abs_total: 0.05577853725450592
    frequency: 0.5170957670460434
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/link_frame_spline-a_net_v0.30'
  seed: 4001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 5.385953668820314
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.3
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 68.73
