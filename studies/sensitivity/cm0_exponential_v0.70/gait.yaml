gait:
  gait: exponential
  period: 1.0001494182015098
  ramp_time: 1.0
  wavelength: 1.4564933556887854
  offset: 0.0
  amplitude: 0.03963973865812881
  exponent: 2.7481343890030376
metrics:
  steady:
    speed: 0.7000380169912864
    power_abs: 2.4050038810765586
    power_net: 1.361829580207171
    te_abs: 0.29107562881683435
    te_net: 0.5140423054144497
    strouhal: 0.4801579887568743
    t_steady: .nan
    joint_power_peak: 0.9544042808493748
    tail_amplitude: 0.3361790700595752
    turn_rate: 6.20894776595778e-11
    converged: true
    cycles: 5.75
    status: limit_cycle
    residual: 1.59945304618747e-09
    power_abs_total: 1.3627971688685907
    frequency: 0.9998506041209537
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/cm0_exponential_v0.70'
  seed: 1001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 0.29107562881683435
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 37.58
