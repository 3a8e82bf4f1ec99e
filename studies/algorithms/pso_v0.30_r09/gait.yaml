gait:
  gait: exponential
  period: 1.3214389891066192
  ramp_time: 1.0
  wavelength: 1.4402015264900132
  offset: 0.0
  amplitude: 6.181814298532352e-05
  exponent: 9.929040099522187
metrics:
  steady:
    speed: 0.30000643389609427
    power_abs: 0.10206389900463166
    power_net: 0.04124923841848628
    te_abs: 2.9393981302093897
    te_net: 7.273017524649455
    strouhal: 0.3512453336646963
    t_steady: .nan
    joint_power_peak: 0.06374140055856307
    tail_amplitude: 0.13924776988211907
    turn_rate: 1.8731532842647138e-07
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 4.730773377682966e-07
    power_abs_total: 0.08067888353507388
    frequency: 0.7567507907997074
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.30_r09'
  seed: 9
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.9393981302093897
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 23.14
