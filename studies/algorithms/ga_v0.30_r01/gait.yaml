gait:
  gait: exponential
  period: 1.8888888888888888
  ramp_time: 1.0
  wavelength: 1.7555555555555555
  offset: 0.0
  amplitude: 0.031746031746031744
  exponent: 2.440944881889764
metrics:
  steady:
    speed: 0.30036085665880685
    power_abs: 0.21735482014119342
    power_net: 0.08517063669950183
    te_abs: 1.381891859880047
    te_net: 3.5265775659108547
    strouhal: 0.39537019080042635
    t_steady: 17.0
    joint_power_peak: 0.07953151213063825
    tail_amplitude: 0.22431259961165817
    turn_rate: 0.00010529748340524487
    converged: true
    cycles: 9
    frequency: 0.5294117647058824
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x3 --out out/studies --no-progress  #
    run algorithms/ga_v0.30_r01'
  seed: 2001
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 1.381891859880047
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 257.78
