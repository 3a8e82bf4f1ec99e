gait:
  gait: exponential
  period: 1.0005455022232297
  ramp_time: 1.0
  wavelength: 1.4779252871662363
  offset: 0.0
  amplitude: 0.04148631835990084
  exponent: 2.683987204847056
metrics:
  steady:
    speed: 0.7000233671988184
    power_abs: 2.5922299846194456
    power_net: 1.4045962669908618
    te_abs: 0.27004678263591103
    te_net: 0.4983804838799082
    strouhal: 0.4816740862454142
    t_steady: .nan
    joint_power_peak: 1.014623952709659
    tail_amplitude: 0.33736704988520383
    turn_rate: 1.3555854143494783e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 4.0905725671245736e-08
    power_abs_total: 1.429975234928134
    frequency: 0.9994547951872078
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.70_r02'
  seed: 1002
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.27004678263591103
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 21.55
