gait:
  gait: exponential
  period: 1.000021255700324
  ramp_time: 1.0
  wavelength: 1.4828327374155938
  offset: 0.0
  amplitude: 0.04184452919123625
  exponent: 2.680806136360267
metrics:
  steady:
    speed: 0.700013863156147
    power_abs: 2.6398049493744424
    power_net: 1.4445028545022838
    te_abs: 0.26517635832224273
    te_net: 0.48460538584213664
    strouhal: 0.4859709480467505
    t_steady: 7.000148789902268
    joint_power_peak: 1.0302953597011784
    tail_amplitude: 0.34019363162404914
    turn_rate: 0.0001923059832949409
    converged: true
    cycles: 7
    frequency: 0.9999787447514711
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/pso_v0.70_r10'
  seed: 1010
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.26517635832224273
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 91.22
