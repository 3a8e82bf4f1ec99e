gait:
  gait: exponential
  period: 1.0000195145826223
  ramp_time: 1.0
  wavelength: 1.4898180423472531
  offset: 0.0
  amplitude: 0.04084718612342733
  exponent: 2.7000670202445667
metrics:
  steady:
    speed: 0.7000001743458165
    power_abs: 2.587498854757867
    power_net: 1.419494042513524
    te_abs: 0.2705315880850201
    te_net: 0.4931335767400005
    strouhal: 0.4822785381450228
    t_steady: .nan
    joint_power_peak: 1.0067160627581517
    tail_amplitude: 0.33760164881146804
    turn_rate: 1.419030763151706e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 3.980174774447936e-08
    power_abs_total: 1.4466665879890588
    frequency: 0.9999804857981892
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.70_r10'
  seed: 1010
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2705315880850201
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 13.96
