gait:
  gait: exponential
  period: 1.4534977313971438
  ramp_time: 1.0
  wavelength: 1.2243642421525847
  offset: 0.0
  amplitude: 0.0001421391103212568
  exponent: 9.17666243648986
metrics:
  steady:
    speed: 0.30001009472568646
    power_abs: 0.11058799658714777
    power_net: 0.04986143217610068
    te_abs: 2.7128630953113118
    te_net: 6.01687680502458
    strouhal: 0.3792452160671006
    t_steady: 15.988475045368581
    joint_power_peak: 0.06765751066101096
    tail_amplitude: 0.16537518289547246
    turn_rate: -2.926258942362557e-05
    converged: true
    cycles: 11
    frequency: 0.687995569858077
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/pso_v0.30_r06'
  seed: 6
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.7128630953113118
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 221.62
