gait:
  gait: exponential
  period: 1.4246069494080456
  ramp_time: 1.0
  wavelength: 1.2747950509712624
  offset: 0.0
  amplitude: 7.657291728149795e-05
  exponent: 9.912195437900019
metrics:
  steady:
    speed: 0.3014581531667206
    power_abs: 0.11129600365754687
    power_net: 0.05526572601068834
    te_abs: 2.7086161520614405
    te_net: 5.4547035735750375
    strouhal: 0.38625278068758523
    t_steady: 15.670676443488501
    joint_power_peak: 0.0715380746440638
    tail_amplitude: 0.16587987970076717
    turn_rate: -2.2886944672654335e-05
    converged: true
    cycles: 11
    frequency: 0.7019480007559427
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x3 --out out/studies --no-progress  #
    run algorithms/pso_v0.30_r03'
  seed: 3
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.7086161520614405
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 208.66
