gait:
  gait: spline
  period: 1.0000007676144043
  ramp_time: 1.0
  wavelength: 1.0654057747341463
  offset: 0.0
  nodes:
  - 0.4124297660406083
  - 0.21445238472769487
  - 0.46997870971524963
  - 0.5153308507386207
  - 0.075473561793907
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 1.0000002639319032
    power_abs: 12.985639054423423
    power_net: 6.824439051799671
    te_abs: 0.07700816723311461
    te_net: 0.14653222870650348
    strouhal: 0.5129018011640633
    t_steady: .nan
    joint_power_peak: 5.48378261472576
    tail_amplitude: 0.5129023302461262
    turn_rate: 6.206866361963445e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 3.484072367512292e-08
    power_abs_total: 7.2995878449325975
    frequency: 0.9999992323861849
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/net_v1.00'
  seed: 19001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.14653222870650318
  objective: efficiency
  parameterization: spline-a
  desired_speed: 1.0
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 112.07
