gait:
  gait: exponential
  period: 1.0
  ramp_time: 1.0
  wavelength: 1.622222222222222
  offset: 0.0
  amplitude: 0.06349206349206349
  exponent: 1.968503937007874
metrics:
  steady:
    speed: 0.7048025812831386
    power_abs: 2.97683878274167
    power_net: 1.5333914980950047
    te_abs: 0.23676209318732908
    te_net: 0.4596364217218784
    strouhal: 0.4653709771331572
    t_steady: .nan
    joint_power_peak: 1.1602833983328342
    tail_amplitude: 0.32799466593770565
    turn_rate: 3.8483812413148653e-08
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 1.323055150451239e-07
    power_abs_total: 1.683585919662993
    frequency: 1.0
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/ga_v0.70_r03'
  seed: 3003
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.23676209318732908
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 12.78
