gait:
  gait: exponential
  period: 1.4542663898738282
  ramp_time: 1.0
  wavelength: 1.279705615666015
  offset: 0.0
  amplitude: 0.00017158845075565055
  exponent: 8.928301336312948
metrics:
  steady:
    speed: 0.3000074000375165
    power_abs: 0.11106310095332877
    power_net: 0.049672430416466545
    te_abs: 2.7012337802776316
    te_net: 6.03971654944557
    strouhal: 0.3770171009040668
    t_steady: 15.99693028861211
    joint_power_peak: 0.06644579988936146
    tail_amplitude: 0.16448904679271295
    turn_rate: -2.1838078198350905e-05
    converged: true
    cycles: 11
    frequency: 0.6876319269723065
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.30_r05'
  seed: 4005
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.7012337802776316
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 81.73
