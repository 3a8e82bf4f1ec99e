gait:
  gait: spline
  period: 1.0000000764791321
  ramp_time: 1.0
  wavelength: 2.287555957940726
  offset: 0.0
  nodes:
  - 1.1637973522502907
  - 1.1473847449756591
  - 0.6485892934648977
  - 0.37497264149411386
  - 0.1480199041452752
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 1.0000004906338933
    power_abs: 179.86034909633435
    power_net: 167.72417069782975
    te_abs: 0.0055598718431169435
    te_net: 0.005962172813097312
    strouhal: 0.9214077710544123
    t_steady: 3.000000229437396
    joint_power_peak: 227.23166955888064
    tail_amplitude: 0.9214082935967955
    turn_rate: 2.31186006643354e-05
    converged: true
    cycles: 3
    frequency: 0.9999999235208737
provenance:
  command: 'swimmer study efficiency --work absolute --out out/studies --no-progress  # run efficiency/absolute_v1.00'
  seed: 9001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.005559871843116947
  objective: efficiency
  parameterization: spline-a
  desired_speed: 1.0
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 81.73
