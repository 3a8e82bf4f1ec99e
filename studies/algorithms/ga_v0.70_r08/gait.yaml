gait:
  gait: exponential
  period: 1.0
  ramp_time: 1.0
  wavelength: 1.5333333333333332
  offset: 0.0
  amplitude: 0.047619047619047616
  exponent: 2.440944881889764
metrics:
  steady:
    speed: 0.7029924977574311
    power_abs: 2.6873827172133766
    power_net: 1.4286648375310005
    te_abs: 0.26159001963307404
    te_net: 0.49206257429302547
    strouhal: 0.4728889561005195
    t_steady: .nan
    joint_power_peak: 1.053350266677973
    tail_amplitude: 0.3324373884110084
    turn_rate: 3.872104317823727e-08
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 1.1245604583837229e-07
    power_abs_total: 1.4906231252582298
    frequency: 1.0
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/ga_v0.70_r08'
  seed: 3008
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.26159001963307404
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 13.67
