gait:
  gait: exponential
  period: 1.0000000000000266
  ramp_time: 1.0
  wavelength: 1.4933333333096013
  offset: 0.0
  amplitude: 0.04073912863896105
  exponent: 2.702339791606121
metrics:
  steady:
    speed: 0.6999999999068056
    power_abs: 2.5871440689694474
    power_net: 1.424144496026078
    te_abs: 0.2705686197775761
    te_net: 0.49152315783972783
    strouhal: 0.4824250510719943
    t_steady: .nan
    joint_power_peak: 1.0048431593671887
    tail_amplitude: 0.3376975357054457
    turn_rate: 1.8438805959516476e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 3.972706182557865e-08
    power_abs_total: 1.4516553580563114
    frequency: 0.9999999999999734
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.70_r05'
  seed: 5005
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.27056861969072427
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 10.72
