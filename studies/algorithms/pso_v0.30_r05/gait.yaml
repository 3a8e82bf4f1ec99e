gait:
  gait: exponential
  period: 1.3040125552640442
  ramp_time: 1.0
  wavelength: 1.598112179546478
  offset: 0.0
  amplitude: 8.847751759118066e-05
  exponent: 9.474901845251807
metrics:
  steady:
    speed: 0.3004428062053413
    power_abs: 0.10899344790831048
    power_net: 0.0441132162548195
    te_abs: 2.756521717324563
    te_net: 6.810720951966793
    strouhal: 0.3550210810168287
    t_steady: 16.952163218432574
    joint_power_peak: 0.06601013206892513
    tail_amplitude: 0.13909058210372688
    turn_rate: 1.1053599817182138e-05
    converged: true
    cycles: 13
    frequency: 0.7668637820726458
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/pso_v0.30_r05'
  seed: 5
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.756521717324563
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 661.82
