gait:
  gait: spline
  period: 1.0000064140805531
  ramp_time: 1.0
  wavelength: 0.6844193722675842
  offset: 0.0
  nodes:
  - 0.22297574900853426
  - 0.2774407900618481
  - 0.4002863314367123
  - 0.6173776954722283
  - 0.7013626550624659
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.6000077559611293
    power_abs: 5.635427711646959
    power_net: 0.09204775579122661
    te_abs: 0.1064706685387996
    te_net: 6.518439812068923
    strouhal: 0.4070467920410714
    t_steady: .nan
    joint_power_peak: 2.1515152376706195
    tail_amplitude: 0.24423279878253706
    turn_rate: 3.3339556660080753e-07
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 5.647393708862427e-07
    power_abs_total: 0.5131415047300669
    frequency: 0.9999935859605871
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/net_v0.60'
  seed: 15001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 6.5184398120672675
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.6
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 96.85
