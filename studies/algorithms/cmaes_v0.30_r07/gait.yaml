gait:
  gait: exponential
  period: 1.3450300727523434
  ramp_time: 1.0
  wavelength: 1.440148708544088
  offset: 0.0
  amplitude: 7.989244277548644e-05
  exponent: 9.649475661113371
metrics:
  steady:
    speed: 0.3000005922508789
    power_abs: 0.10297688402844705
    power_net: 0.04225559547947706
    te_abs: 2.913280927863428
    te_net: 7.099665472625628
    strouhal: 0.35360767424255324
    t_steady: .nan
    joint_power_peak: 0.06346096580600644
    tail_amplitude: 0.14268416842586557
    turn_rate: 1.0962883211620102e-07
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 2.844748106872939e-07
    power_abs_total: 0.0805084465398676
    frequency: 0.7434778004284274
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.30_r07'
  seed: 4007
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.913280927863428
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 16.12
