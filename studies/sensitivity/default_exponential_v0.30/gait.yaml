gait:
  gait: exponential
  period: 1.803939992407817
  ramp_time: 1.0
  wavelength: 1.450364502218477
  offset: 0.0
  amplitude: 0.004571724076069311
  exponent: 5.086379107245688
metrics:
  steady:
    speed: 0.3005331274297399
    power_abs: 0.1348677770781571
    power_net: 0.05913155568748258
    te_abs: 2.228353828769479
    te_net: 5.082449192070877
    strouhal: 0.39063319806480007
    t_steady: .nan
    joint_power_peak: 0.0599834837911961
    tail_amplitude: 0.21177933812859062
    turn_rate: -1.8587942832782433e-11
    converged: true
    cycles: 7.0
    status: limit_cycle
    residual: 1.2567743461967903e-10
    power_abs_total: 0.0815821253808593
    frequency: 0.5543421644892109
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/default_exponential_v0.30'
  seed: 1
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 2.228353828769479
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 47.07
