gait:
  gait: exponential
  period: 2.079365079365079
  ramp_time: 1.0
  wavelength: 1.622222222222222
  offset: 0.0
  amplitude: 0.015873015873015872
  exponent: 3.7007874015748032
metrics:
  steady:
    speed: 0.30051033859546433
    power_abs: 0.16834513524002984
    power_net: 0.09342184952154542
    te_abs: 1.7850847793551665
    te_net: 3.2167029462006007
    strouhal: 0.44068276090716385
    t_steady: 16.634920634920633
    joint_power_peak: 0.06853217075871815
    tail_amplitude: 0.2753697470767438
    turn_rate: 6.214786693175508e-05
    converged: true
    cycles: 8
    frequency: 0.4809160305343512
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x3 --out out/studies --no-progress  #
    run algorithms/ga_v0.30_r03'
  seed: 2003
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 1.7850847793551665
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 60.74
