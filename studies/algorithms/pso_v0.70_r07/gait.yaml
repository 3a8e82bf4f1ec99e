gait:
  gait: exponential
  period: 1.0000177334013602
  ramp_time: 1.0
  wavelength: 1.482957030416221
  offset: 0.0
  amplitude: 0.04114121871730071
  exponent: 2.6921116754161223
metrics:
  steady:
    speed: 0.7000099856253664
    power_abs: 2.5878317703806353
    power_net: 1.4086377063084174
    te_abs: 0.27050057644295955
    te_net: 0.49694111018784637
    strouhal: 0.48166487373857564
    t_steady: .nan
    joint_power_peak: 1.0104862041355973
    tail_amplitude: 0.33717620051684605
    turn_rate: 1.0051856098863208e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 4.043288050647053e-08
    power_abs_total: 1.435286542020484
    frequency: 0.9999822669131077
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.70_r07'
  seed: 1007
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.27050057644295955
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 14.61
