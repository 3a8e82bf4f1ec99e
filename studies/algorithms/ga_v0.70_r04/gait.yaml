gait:
  gait: exponential
  period: 1.0
  ramp_time: 1.0
  wavelength: 1.622222222222222
  offset: 0.0
  amplitude: 0.06349206349206349
  exponent: 1.968503937007874
metrics:
  steady:
    speed: 0.7006287240646633
    power_abs: 2.9837063083033626
    power_net: 1.5307154286822313
    te_abs: 0.2348182601333389
    te_net: 0.45771324371364275
    strouhal: 0.4673704842779254
    t_steady: 7.0
    joint_power_peak: 1.1619769241641933
    tail_amplitude: 0.32745318606512663
    turn_rate: 0.0004066173624496794
    converged: true
    cycles: 7
    frequency: 1.0
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/ga_v0.70_r04'
  seed: 3004
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2348182601333389
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 87.94
