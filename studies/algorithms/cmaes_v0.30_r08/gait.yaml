gait:
  gait: exponential
  period: 1.3468858257190888
  ramp_time: 1.0
  wavelength: 1.4036080414252998
  offset: 0.0
  amplitude: 7.651342438118798e-05
  exponent: 9.710330349615724
metrics:
  steady:
    speed: 0.3000112809593281
    power_abs: 0.10281210413985087
    power_net: 0.04203465427275023
    te_abs: 2.918054089732817
    te_net: 7.13723679068811
    strouhal: 0.3539261442842241
    t_steady: .nan
    joint_power_peak: 0.06359099138836379
    tail_amplitude: 0.143014809738307
    turn_rate: 1.2472834315010647e-07
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 3.227832008962998e-07
    power_abs_total: 0.07963722189218098
    frequency: 0.742453429165839
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.30_r08'
  seed: 4008
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.918054089732817
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 16.07
