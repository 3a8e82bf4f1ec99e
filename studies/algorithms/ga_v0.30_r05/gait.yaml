gait:
  gait: exponential
  period: 1.9523809523809523
  ramp_time: 1.0
  wavelength: 1.4888888888888887
  offset: 0.0
  amplitude: 0.015873015873015872
  exponent: 3.543307086614173
metrics:
  steady:
    speed: 0.3005050612315353
    power_abs: 0.1658866188074555
    power_net: 0.06626805241301356
    te_abs: 1.8115087485165475
    te_net: 4.534689798315588
    strouhal: 0.3965835276592767
    t_steady: 17.57142857142857
    joint_power_peak: 0.06729440774870749
    tail_amplitude: 0.23267569751283038
    turn_rate: 3.7037610527325775e-05
    converged: true
    cycles: 9
    frequency: 0.5121951219512195
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/ga_v0.30_r05'
  seed: 2005
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 1.8115087485165475
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 91.77
