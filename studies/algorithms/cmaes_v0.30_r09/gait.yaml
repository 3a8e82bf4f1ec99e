gait:
  gait: exponential
  period: 1.4515187229280142
  ramp_time: 1.0
  wavelength: 1.280436090050792
  offset: 0.0
  amplitude: 0.00015931450685131108
  exponent: 9.017871885415262
metrics:
  steady:
    speed: 0.3000037812276975
    power_abs: 0.11083388231734118
    power_net: 0.05003594407363878
    te_abs: 2.7067876262668698
    te_net: 5.995765379907225
    strouhal: 0.37773076396699007
    t_steady: 15.966705952208157
    joint_power_peak: 0.06684699938807258
    tail_amplitude: 0.16448705602110633
    turn_rate: -2.186770079143217e-05
    converged: true
    cycles: 11
    frequency: 0.6889335867351354
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.30_r09'
  seed: 4009
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.7067876262668698
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 65.88
