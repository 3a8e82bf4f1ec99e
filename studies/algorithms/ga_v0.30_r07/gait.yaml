gait:
  gait: exponential
  period: 2.079365079365079
  ramp_time: 1.0
  wavelength: 1.4
  offset: 0.0
  amplitude: 0.015873015873015872
  exponent: 3.779527559055118
metrics:
  steady:
    speed: 0.30101395605848413
    power_abs: 0.16512266417619298
    power_net: 0.07973443177190026
    te_abs: 1.8229717741066078
    te_net: 3.7752066374487723
    strouhal: 0.43663490576495306
    t_steady: 16.634920634920633
    joint_power_peak: 0.06980388179557646
    tail_amplitude: 0.27329760705105843
    turn_rate: 2.285324795220876e-05
    converged: true
    cycles: 8
    frequency: 0.4809160305343512
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/ga_v0.30_r07'
  seed: 2007
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 1.8229717741066078
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 108.77
