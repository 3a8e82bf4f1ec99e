gait:
  gait: exponential
  period: 1.9523809523809523
  ramp_time: 1.0
  wavelength: 1.7999999999999998
  offset: 0.0
  amplitude: 0.007936507936507936
  exponent: 4.488188976377953
metrics:
  steady:
    speed: 0.3002073023204725
    power_abs: 0.1550255127908035
    power_net: 0.09282843450649321
    te_abs: 1.936502559585673
    te_net: 3.23400156338383
    strouhal: 0.4324215120033195
    t_steady: .nan
    joint_power_peak: 0.06323038057282636
    tail_amplitude: 0.25345047233038626
    turn_rate: -3.176678844707302e-09
    converged: true
    cycles: 4.5
    status: limit_cycle
    residual: 1.0037096526870315e-08
    power_abs_total: 0.11011122991455427
    frequency: 0.5121951219512195
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/ga_v0.30_r09'
  seed: 2009
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 1.936502559585673
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 12.87
