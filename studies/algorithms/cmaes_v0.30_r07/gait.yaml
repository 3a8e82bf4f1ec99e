gait:
  gait: exponential
  period: 1.4248081166282907
  ramp_time: 1.0
  wavelength: 1.281235063277994
  offset: 0.0
  amplitude: 0.00011992733637482217
  exponent: 9.332930728830725
metrics:
  steady:
    speed: 0.30000440153300145
    power_abs: 0.1100393117147989
    power_net: 0.0493884201938555
    te_abs: 2.7263384045018033
    te_net: 6.074387485071359
    strouhal: 0.376019493453355
    t_steady: 15.672889282911196
    joint_power_peak: 0.06776253318072696
    tail_amplitude: 0.16072904603090937
    turn_rate: -2.4106881342028715e-05
    converged: true
    cycles: 11
    frequency: 0.7018488934260358
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.30_r07'
  seed: 4007
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.7263384045018033
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 73.72
