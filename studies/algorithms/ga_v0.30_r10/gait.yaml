gait:
  gait: exponential
  period: 2.142857142857143
  ramp_time: 1.0
  wavelength: 1.622222222222222
  offset: 0.0
  amplitude: 0.03968253968253968
  exponent: 2.440944881889764
metrics:
  steady:
    speed: 0.3043149280751257
    power_abs: 0.2080209946240119
    power_net: 0.09678195023713845
    te_abs: 1.4629048795058428
    te_net: 3.144335563909209
    strouhal: 0.4280824329998237
    t_steady: .nan
    joint_power_peak: 0.07975532442938331
    tail_amplitude: 0.27915401744692747
    turn_rate: -1.3060766609144144e-09
    converged: true
    cycles: 5.3125
    status: limit_cycle
    residual: 1.1526387708024418e-08
    power_abs_total: 0.11790926014685106
    frequency: 0.4666666666666667
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/ga_v0.30_r10'
  seed: 2010
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 1.4629048795058428
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 13.31
