gait:
  gait: spline
  period: 1.3300946309384194
  ramp_time: 1.0
  wavelength: 0.5809869822933168
  offset: 0.0
  nodes:
  - 1.1828410935970579e-05
  - 0.1677133488380322
  - 0.32892643611183703
  - 0.6243999417513868
  - 0.8505541900578185
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.40000079086046586
    power_abs: 1.6262369216885448
    power_net: 0.021542504164822816
    te_abs: 0.24596710696073693
    te_net: 18.56798020323167
    strouhal: 0.3948708196381223
    t_steady: .nan
    joint_power_peak: 0.691956153314993
    tail_amplitude: 0.210086638218188
    turn_rate: 4.702514073700923e-07
    converged: true
    cycles: 4.5
    status: limit_cycle
    residual: 9.778165259565466e-07
    power_abs_total: 0.13654900274283469
    frequency: 0.7518262060004496
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/net_v0.40'
  seed: 13001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 18.567980203231613
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.4
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 51.51
