gait:
  gait: spline
  period: 1.000000859161351
  ramp_time: 1.0
  wavelength: 0.9058858181122063
  offset: 0.0
  nodes:
  - 0.3713681060704252
  - 0.1983186119276907
  - 0.4283045236501156
  - 0.5330366093632088
  - 0.11531439497853034
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.9000017636006883
    power_abs: 8.195836122238486
    power_net: 3.0765809467401657
    te_abs: 0.10981207410414588
    te_net: 0.29253310060126897
    strouhal: 0.4591947597758042
    t_steady: 6.000005154968106
    joint_power_peak: 4.205937423351755
    tail_amplitude: 0.41327644870526514
    turn_rate: -0.0002163386719438659
    converged: true
    cycles: 6
    frequency: 0.9999991408393872
provenance:
  command: 'swimmer study efficiency --work net --out out/studies --no-progress  # run efficiency/net_v0.90'
  seed: 18001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.29253310060126886
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.9
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 319.13
