gait:
  gait: spline
  period: 1.800168581198175
  ramp_time: 1.0
  wavelength: 1.1815219762890208
  offset: 0.0
  nodes:
  - 0.11275513252703513
  - 0.04570847459931746
  - 0.06937119156296209
  - 0.13512020508329123
  - 0.5201710491615906
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.300056745508263
    power_abs: 0.1048090462898512
    power_net: 0.0701901924735478
    te_abs: 2.8628897612373168
    te_net: 4.274909854697204
    strouhal: 0.3129107591498671
    t_steady: .nan
    joint_power_peak: 0.04754952595565464
    tail_amplitude: 0.16901959949963707
    turn_rate: 2.551903902404345e-09
    converged: true
    cycles: 8.0
    status: limit_cycle
    residual: 4.0253500930333984e-09
    power_abs_total: 0.0701901924735478
    frequency: 0.5555035291941434
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/link_frame_spline-a_v0.30'
  seed: 2001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 2.8628897612373203
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 47.64
