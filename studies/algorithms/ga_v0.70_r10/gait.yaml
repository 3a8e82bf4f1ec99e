gait:
  gait: exponential
  period: 1.0634920634920635
  ramp_time: 1.0
  wavelength: 1.7111111111111108
  offset: 0.0
  amplitude: 0.12698412698412698
  exponent: 1.1023622047244095
metrics:
  steady:
    speed: 0.7033899056887319
    power_abs: 4.177132591640695
    power_net: 2.2899425795314152
    te_abs: 0.16839061012723427
    te_net: 0.30716486604335064
    strouhal: 0.5117205527310941
    t_steady: .nan
    joint_power_peak: 1.57192383915046
    tail_amplitude: 0.3827923456943202
    turn_rate: 5.018665543777718e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 6.282520894155495e-08
    power_abs_total: 2.483161813300803
    frequency: 0.9402985074626866
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/ga_v0.70_r10'
  seed: 3010
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.16839061012723427
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 10.49
