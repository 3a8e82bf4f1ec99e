gait:
  gait: exponential
  period: 1.3503332958389371
  ramp_time: 1.0
  wavelength: 1.4018378032983412
  offset: 0.0
  amplitude: 8.41261965205013e-05
  exponent: 9.597920068884276
metrics:
  steady:
    speed: 0.30000034111666646
    power_abs: 0.10319806892689525
    power_net: 0.04183755617916128
    te_abs: 2.907034445859491
    te_net: 7.1705990625258496
    strouhal: 0.35348047845901287
    t_steady: .nan
    joint_power_peak: 0.06333282361658842
    tail_amplitude: 0.1431951006682845
    turn_rate: 1.2221804015228575e-07
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 3.1853660250965676e-07
    power_abs_total: 0.07949392995164703
    frequency: 0.7405579075043977
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.30_r02'
  seed: 4002
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.907034445859491
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 15.42
