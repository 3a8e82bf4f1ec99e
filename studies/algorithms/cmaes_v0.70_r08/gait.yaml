gait:
  gait: exponential
  period: 1.000000000000005
  ramp_time: 1.0
  wavelength: 1.4933333332859737
  offset: 0.0
  amplitude: 0.04073912863769258
  exponent: 2.7023397916800547
metrics:
  steady:
    speed: 0.6999999999075174
    power_abs: 2.587144068983598
    power_net: 1.4241444960495844
    te_abs: 0.27056861977637137
    te_net: 0.49152315783211475
    strouhal: 0.4824250510782156
    t_steady: .nan
    joint_power_peak: 1.004843159377236
    tail_amplitude: 0.3376975357101367
    turn_rate: 1.8438799176748082e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 3.972710095102934e-08
    power_abs_total: 1.4516553580685772
    frequency: 0.9999999999999949
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.70_r08'
  seed: 5008
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2705686196908411
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 16.96
