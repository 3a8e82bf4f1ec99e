gait:
  gait: exponential
  period: 1.0000197253991683
  ramp_time: 1.0
  wavelength: 1.4843259106662074
  offset: 0.0
  amplitude: 0.04179466139117785
  exponent: 2.68188138907454
metrics:
  steady:
    speed: 0.7000135927580019
    power_abs: 2.639626833091699
    power_net: 1.4465957506466247
    te_abs: 0.2651941494086501
    te_net: 0.48390408477634306
    strouhal: 0.48605684828633305
    t_steady: 7.000138077794178
    joint_power_peak: 1.0295148714536713
    tail_amplitude: 0.3402531121496155
    turn_rate: 0.00019312777443817388
    converged: true
    cycles: 7
    frequency: 0.9999802749899154
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/pso_v0.70_r05'
  seed: 1005
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2651941494086501
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 113.43
