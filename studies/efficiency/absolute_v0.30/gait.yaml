gait:
  gait: spline
  period: 1.2005647875430907
  ramp_time: 1.0
  wavelength: 1.5059386098498944
  offset: 0.0
  nodes:
  - 0.07718609183489467
  - 5.642433225031523e-06
  - 0.0019039376940436445
  - 0.037759564357204456
  - 0.4552414759584962
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.3000006871340358
    power_abs: 0.09385123024250488
    power_net: 0.03870772197563577
    te_abs: 3.196555722912267
    te_net: 7.750409267764933
    strouhal: 0.34062705884426747
    t_steady: .nan
    joint_power_peak: 0.0779890115417416
    tail_amplitude: 0.12268373675976571
    turn_rate: -3.4496305381937573e-07
    converged: true
    cycles: 6.6875
    status: limit_cycle
    residual: 7.890658741807671e-07
    power_abs_total: 0.08259427444141804
    frequency: 0.8329413042726842
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/absolute_v0.30'
  seed: 2001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 3.1965557229121546
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 55.74
