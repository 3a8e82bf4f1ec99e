gait:
  gait: spline
  period: 2.204070539895272
  ramp_time: 1.0
  wavelength: 0.4958681632187553
  offset: 0.0
  nodes:
  - 0.0003642319660842803
  - 0.019902148251914664
  - 0.1282050622894963
  - 0.39753261768544584
  - 0.7983492373084611
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.20004204803458583
    power_abs: 0.13464227616432872
    power_net: 0.0029624356080742505
    te_abs: 1.4857298445433123
    te_net: 67.52620968008969
    strouhal: 0.331680252426245
    t_steady: .nan
    joint_power_peak: 0.06769136642045664
    tail_amplitude: 0.14624007368333453
    turn_rate: 1.3560680067777833e-08
    converged: true
    cycles: 6.5
    status: limit_cycle
    residual: 5.056538892716521e-08
    power_abs_total: 0.010712802942979298
    frequency: 0.4537059871266715
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/net_v0.20'
  seed: 11001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 67.52620968008978
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.2
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 108.23
