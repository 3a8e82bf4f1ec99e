gait:
  gait: exponential
  period: 1.3517987269106948
  ramp_time: 1.0
  wavelength: 1.4399206810969452
  offset: 0.0
  amplitude: 8.103666990805728e-05
  exponent: 9.643245593751846
metrics:
  steady:
    speed: 0.3000051058218312
    power_abs: 0.1030084822412649
    power_net: 0.04285365863003877
    te_abs: 2.9124310862008804
    te_net: 7.000688282226133
    strouhal: 0.3550779611591778
    t_steady: .nan
    joint_power_peak: 0.06360770127900382
    tail_amplitude: 0.144000631518223
    turn_rate: 8.697659718996481e-08
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 2.2667121055933426e-07
    power_abs_total: 0.0805418293464022
    frequency: 0.7397550982203758
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.30_r01'
  seed: 4001
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.9124310862008804
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 16.2
