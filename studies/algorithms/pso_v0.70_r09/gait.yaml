gait:
  gait: exponential
  period: 1.0000107146323431
  ramp_time: 1.0
  wavelength: 1.4792785981691494
  offset: 0.0
  amplitude: 0.04152718476923312
  exponent: 2.678420290733295
metrics:
  steady:
    speed: 0.7000199094347421
    power_abs: 2.5884166599554477
    power_net: 1.3985066805974045
    te_abs: 0.27044328691918984
    te_net: 0.5005481340537554
    strouhal: 0.480667405363658
    t_steady: .nan
    joint_power_peak: 1.0133130212362942
    tail_amplitude: 0.3364803587956069
    turn_rate: 1.4082287991671766e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 4.2131542996240186e-08
    power_abs_total: 1.4257767129885193
    frequency: 0.999989285482459
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.70_r09'
  seed: 1009
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.27044328691918984
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 13.94
