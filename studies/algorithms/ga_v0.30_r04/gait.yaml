gait:
  gait: exponential
  period: 1.8253968253968254
  ramp_time: 1.0
  wavelength: 1.622222222222222
  offset: 0.0
  amplitude: 0.007936507936507936
  exponent: 4.330708661417323
metrics:
  steady:
    speed: 0.30018334389079215
    power_abs: 0.1509253309333897
    power_net: 0.06643223773484151
    te_abs: 1.98895269623942
    te_net: 4.518639656381105
    strouhal: 0.3926444866840413
    t_steady: 16.428571428571427
    joint_power_peak: 0.06075387147528073
    tail_amplitude: 0.21515100828422853
    turn_rate: 6.361767860260599e-05
    converged: true
    cycles: 9
    frequency: 0.5478260869565218
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/ga_v0.30_r04'
  seed: 2004
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 1.98895269623942
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 107.04
