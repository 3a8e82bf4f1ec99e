gait:
  gait: exponential
  period: 1.320071716643005
  ramp_time: 1.0
  wavelength: 1.4212178180865762
  offset: 0.0
  amplitude: 6.449648336780451e-05
  exponent: 9.876051123536241
metrics:
  steady:
    speed: 0.30001927566607955
    power_abs: 0.10232017971135092
    power_net: 0.040637232391280094
    te_abs: 2.932161344052026
    te_net: 7.382866844309443
    strouhal: 0.3499691817131735
    t_steady: .nan
    joint_power_peak: 0.06351197980197973
    tail_amplitude: 0.1386042306002615
    turn_rate: 2.1668198415861772e-07
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 5.475778951000245e-07
    power_abs_total: 0.08015609405752804
    frequency: 0.757534600122363
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.30_r06'
  seed: 6
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.932161344052026
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 30.16
