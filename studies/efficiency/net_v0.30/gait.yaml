gait:
  gait: spline
  period: 1.7970161514985836
  ramp_time: 1.0
  wavelength: 0.5900079986049953
  offset: 0.0
  nodes:
  - 9.014462977925481e-06
  - 0.19540121538051225
  - 0.36498803836797983
  - 0.6746909686149541
  - 0.8676593323670589
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.2999998266194414
    power_abs: 0.7753904952988743
    power_net: 0.009457914152807514
    te_abs: 0.386901604337833
    te_net: 31.719449106057766
    strouhal: 0.4163006543116504
    t_steady: 12.579113060490085
    joint_power_peak: 0.3217251027921739
    tail_amplitude: 0.22442957019741683
    turn_rate: 7.581693208067595e-05
    converged: true
    cycles: 7
    frequency: 0.5564780256237937
provenance:
  command: 'swimmer study efficiency --work net --out out/studies --no-progress  # run efficiency/net_v0.30'
  seed: 12001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 31.719148497875906
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.3
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 243.25
