gait:
  gait: exponential
  period: 1.0000000000000007
  ramp_time: 1.0
  wavelength: 1.493333333297435
  offset: 0.0
  amplitude: 0.040739128637460154
  exponent: 2.7023397917050795
metrics:
  steady:
    speed: 0.6999999999103399
    power_abs: 2.5871440690422993
    power_net: 1.4241444961282181
    te_abs: 0.27056861977132324
    te_net: 0.4915231578069573
    strouhal: 0.482425051084813
    t_steady: .nan
    joint_power_peak: 1.0048431593911238
    tail_amplitude: 0.33769753571611505
    turn_rate: 1.8438695926006875e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 3.9727075055616246e-08
    power_abs_total: 1.4516553581402856
    frequency: 0.9999999999999993
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.70_r06'
  seed: 5006
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.270568619690934
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 11.63
