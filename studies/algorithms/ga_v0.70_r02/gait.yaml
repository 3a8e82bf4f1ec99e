gait:
  gait: exponential
  period: 1.0
  ramp_time: 1.0
  wavelength: 1.5777777777777775
  offset: 0.0
  amplitude: 0.047619047619047616
  exponent: 2.440944881889764
metrics:
  steady:
    speed: 0.7034684511609707
    power_abs: 2.7639884972040054
    power_net: 1.5349895775248226
    te_abs: 0.2545120762523379
    te_net: 0.4582887476638875
    strouhal: 0.4797094447696887
    t_steady: 7.0
    joint_power_peak: 1.0692365790160971
    tail_amplitude: 0.3374604601194221
    turn_rate: 0.00028764585784479824
    converged: true
    cycles: 7
    frequency: 1.0
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/ga_v0.70_r02'
  seed: 3002
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2545120762523379
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 98.28
