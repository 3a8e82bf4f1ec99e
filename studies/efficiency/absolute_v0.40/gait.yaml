gait:
  gait: spline
  period: 1.0000987884163988
  ramp_time: 1.0
  wavelength: 1.4407052105169293
  offset: 0.0
  nodes:
  - 0.08997233307726041
  - 0.00013292430303698705
  - 0.006159223390889296
  - 0.05867272835106946
  - 0.5128254903398948
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.4000005182757292
    power_abs: 0.24382707102308074
    power_net: 0.11734616331244259
    te_abs: 1.6405090566742895
    te_net: 3.408722594625434
    strouhal: 0.3680126785960601
    t_steady: 12.001185460996785
    joint_power_peak: 0.18857141505644467
    tail_amplitude: 0.14721980434519877
    turn_rate: -6.637411102468185e-06
    converged: true
    cycles: 12
    frequency: 0.9999012213417885
provenance:
  command: 'swimmer study efficiency --work absolute --out out/studies --no-progress  # run efficiency/absolute_v0.40'
  seed: 3001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 1.6405090566742886
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.4
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 187.24
