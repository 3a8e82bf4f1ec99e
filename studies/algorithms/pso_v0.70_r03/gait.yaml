gait:
  gait: exponential
  period: 1.0000426865113086
  ramp_time: 1.0
  wavelength: 1.471176310238459
  offset: 0.0
  amplitude: 0.041339273243255856
  exponent: 2.709572189805523
metrics:
  steady:
    speed: 0.7000170649861365
    power_abs: 2.6400116981587747
    power_net: 1.446115852811549
    te_abs: 0.2651568042195987
    te_net: 0.4840670708540801
    strouhal: 0.48770191636408966
    t_steady: 7.00029880557916
    joint_power_peak: 1.032138266720474
    tail_amplitude: 0.34141423724192577
    turn_rate: 0.00017821331071968778
    converged: true
    cycles: 7
    frequency: 0.9999573153107519
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x3 --out out/studies --no-progress  #
    run algorithms/pso_v0.70_r03'
  seed: 1003
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2651568042195987
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 102.57
