gait:
  gait: exponential
  period: 1.348378163822273
  ramp_time: 1.0
  wavelength: 1.4400425494794429
  offset: 0.0
  amplitude: 8.250393714049137e-05
  exponent: 9.614996699569744
metrics:
  steady:
    speed: 0.30000323592592
    power_abs: 0.10309829768226537
    power_net: 0.04241891956798352
    te_abs: 2.9098757464501332
    te_net: 7.072392200963861
    strouhal: 0.35399059402833705
    t_steady: .nan
    joint_power_peak: 0.06343228977432395
    tail_amplitude: 0.1431955007059998
    turn_rate: 1.0052617077684725e-07
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 2.618522627885385e-07
    power_abs_total: 0.08048890281679927
    frequency: 0.7416317075065063
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.30_r06'
  seed: 4006
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.9098757464501332
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 15.87
