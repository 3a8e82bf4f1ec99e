gait:
  gait: exponential
  period: 1.368704087447603
  ramp_time: 1.0
  wavelength: 1.396726133361215
  offset: 0.0
  amplitude: 0.00011731711130235366
  exponent: 9.245398970129042
metrics:
  steady:
    speed: 0.3001540222774336
    power_abs: 0.10950516564849075
    power_net: 0.04530027789572483
    te_abs: 2.7410033170574035
    te_net: 6.625875959709297
    strouhal: 0.3624761862685867
    t_steady: 16.42444904937124
    joint_power_peak: 0.06574147048627517
    tail_amplitude: 0.14891320526302237
    turn_rate: -6.52628900626509e-06
    converged: true
    cycles: 12
    frequency: 0.7306181147342282
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x3 --out out/studies --no-progress  #
    run algorithms/pso_v0.30_r01'
  seed: 1
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.7410033170574035
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 275.75
