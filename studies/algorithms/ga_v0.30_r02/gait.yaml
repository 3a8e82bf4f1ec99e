gait:
  gait: exponential
  period: 1.8888888888888888
  ramp_time: 1.0
  wavelength: 1.6666666666666665
  offset: 0.0
  amplitude: 0.007936507936507936
  exponent: 4.409448818897638
metrics:
  steady:
    speed: 0.3002012081420126
    power_abs: 0.1495621866802426
    power_net: 0.07541714083702328
    te_abs: 2.0071999133298957
    te_net: 3.9805434787132614
    strouhal: 0.40893561619074337
    t_steady: 17.0
    joint_power_peak: 0.06116671468420225
    tail_amplitude: 0.23188560250632356
    turn_rate: 5.5080373019739935e-05
    converged: true
    cycles: 9
    frequency: 0.5294117647058824
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x3 --out out/studies --no-progress  #
    run algorithms/ga_v0.30_r02'
  seed: 2002
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.0071999133298957
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 262.4
