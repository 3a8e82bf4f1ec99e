gait:
  gait: exponential
  period: 1.8888888888888888
  ramp_time: 1.0
  wavelength: 1.3555555555555554
  offset: 0.0
  amplitude: 0.007936507936507936
  exponent: 4.488188976377953
metrics:
  steady:
    speed: 0.3003712457460303
    power_abs: 0.14723768371393706
    power_net: 0.05972452439553842
    te_abs: 2.040043269966207
    te_net: 5.029278153087625
    strouhal: 0.3987021556952526
    t_steady: 17.0
    joint_power_peak: 0.061199115599326184
    tail_amplitude: 0.2262108082436425
    turn_rate: 6.315959071576443e-06
    converged: true
    cycles: 9
    frequency: 0.5294117647058824
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/ga_v0.30_r10'
  seed: 2010
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.040043269966207
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 107.85
