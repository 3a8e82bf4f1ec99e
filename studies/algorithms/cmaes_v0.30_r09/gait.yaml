gait:
  gait: exponential
  period: 1.3453812439553379
  ramp_time: 1.0
  wavelength: 1.4397488124616138
  offset: 0.0
  amplitude: 7.479750194387199e-05
  exponent: 9.732388232226318
metrics:
  steady:
    speed: 0.3000066220082439
    power_abs: 0.10270323923090545
    power_net: 0.04262767044977363
    te_abs: 2.921101848927526
    te_net: 7.037837602731047
    strouhal: 0.35458188060738505
    t_steady: .nan
    joint_power_peak: 0.06373473710093512
    tail_amplitude: 0.1431175024992173
    turn_rate: 1.011504369088855e-07
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 2.613963774000589e-07
    power_abs_total: 0.08059674833912801
    frequency: 0.7432837379686235
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.30_r09'
  seed: 4009
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.921101848927526
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 16.21
