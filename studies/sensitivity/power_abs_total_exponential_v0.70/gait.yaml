gait:
  gait: exponential
  period: 1.0051087168998234
  ramp_time: 1.0
  wavelength: 1.1860492839342045
  offset: 0.0
  amplitude: 0.0775631518503595
  exponent: 2.0273408712584087
metrics:
  steady:
    speed: 0.7001772941316778
    power_abs: 3.419211530526688
    power_net: 1.0313331497656517
    te_abs: 0.20477741370503158
    te_net: 0.6789050602036578
    strouhal: 0.47527230940581977
    t_steady: .nan
    joint_power_peak: 1.394305073073009
    tail_amplitude: 0.3344749322266044
    turn_rate: 6.008026046754049e-10
    converged: true
    cycles: 5.75
    status: limit_cycle
    residual: 1.152591003809279e-09
    power_abs_total: 1.047828276997074
    frequency: 0.9949172494338913
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/power_abs_total_exponential_v0.70'
  seed: 1001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 0.6682175977711595
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 54.54
