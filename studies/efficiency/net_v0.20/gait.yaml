gait:
  gait: spline
  period: 1.7015616086238918
  ramp_time: 1.0
  wavelength: 0.43268779924834316
  offset: 0.0
  nodes:
  - 0.049747716477480636
  - 0.030394455108383817
  - 0.057394646491089676
  - 0.24563857239982193
  - 0.6879677215378264
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.2000019608867843
    power_abs: 0.12244226065262896
    power_net: 0.0033890614515681376
    te_abs: 1.633438976222382
    te_net: 59.013967065791114
    strouhal: 0.30481413815483804
    t_steady: 25.52342412935838
    joint_power_peak: 0.07146000160699281
    tail_amplitude: 0.10373302408361895
    turn_rate: -6.586532082955284e-06
    converged: true
    cycles: 15
    frequency: 0.5876954410182846
provenance:
  command: 'swimmer study efficiency --work net --out out/studies --no-progress  # run efficiency/net_v0.20'
  seed: 11001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 59.013967065791306
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.2
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 475.99
