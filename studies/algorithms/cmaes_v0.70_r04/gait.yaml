gait:
  gait: exponential
  period: 1.000000000000001
  ramp_time: 1.0
  wavelength: 1.493333333293232
  offset: 0.0
  amplitude: 0.0407391286422682
  exponent: 2.7023397915156693
metrics:
  steady:
    speed: 0.6999999999119325
    power_abs: 2.587144069076479
    power_net: 1.4241444960623795
    te_abs: 0.2705686197683642
    te_net: 0.4915231578307989
    strouhal: 0.48242505107439265
    t_steady: .nan
    joint_power_peak: 1.0048431594210967
    tail_amplitude: 0.33769753570958927
    turn_rate: 1.8438621705862947e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 3.9727045202228825e-08
    power_abs_total: 1.451655358087514
    frequency: 0.9999999999999989
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.70_r04'
  seed: 5004
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2705686196908055
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 13.66
