gait:
  gait: exponential
  period: 2.079365079365079
  ramp_time: 1.0
  wavelength: 1.5333333333333332
  offset: 0.0
  amplitude: 0.03968253968253968
  exponent: 2.3622047244094486
metrics:
  steady:
    speed: 0.30081594325651967
    power_abs: 0.20667291600466595
    power_net: 0.07931837805813967
    te_abs: 1.4555170027684146
    te_net: 3.792512537712562
    strouhal: 0.4057744440525946
    t_steady: .nan
    joint_power_peak: 0.07898585182032537
    tail_amplitude: 0.253814417459624
    turn_rate: -4.602950470715287e-08
    converged: true
    cycles: 4.5
    status: limit_cycle
    residual: 2.2069598625756952e-07
    power_abs_total: 0.10924870829956246
    frequency: 0.4809160305343512
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/ga_v0.30_r06'
  seed: 2006
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 1.4555170027684146
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 12.85
