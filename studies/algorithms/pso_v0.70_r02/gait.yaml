gait:
  gait: exponential
  period: 1.00000089144892
  ramp_time: 1.0
  wavelength: 1.4854279476065075
  offset: 0.0
  amplitude: 0.042113419503166306
  exponent: 2.668103905851104
metrics:
  steady:
    speed: 0.7000070659608809
    power_abs: 2.6402108136318962
    power_net: 1.4413672023146944
    te_abs: 0.2651330198128934
    te_net: 0.4856549148868784
    strouhal: 0.4851486203610079
    t_steady: 7.00000624014244
    joint_power_peak: 1.030418458544204
    tail_amplitude: 0.33960776503658396
    turn_rate: 0.00019681425284259353
    converged: true
    cycles: 7
    frequency: 0.9999991085518747
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x3 --out out/studies --no-progress  #
    run algorithms/pso_v0.70_r02'
  seed: 1002
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2651330198128934
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 67.11
