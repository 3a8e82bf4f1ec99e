gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.4782121389510602
  wavelength: 1.319489225919917
  offset: 0.0
  nodes:
  - 0.4407433008724561
  - 0.2982310825113052
  - 0.47710000338198266
  - 0.6031372202368198
  - 0.09176412659236173
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.754110174215349
    accel_peak: 3.467090272343042
    window_speed_peak: 1.1311652613230234
    window_speed_end: 1.1311652613230234
    window_power_avg: 21.461609362304376
    window_power_peak: 37.973170331060274
    window_joint_power_peak: 9.999966331068547
  steady:
    speed: 1.0111699627118702
    power_abs: 22.547666863613806
    power_net: 15.063464298735312
    te_abs: 0.04484588001180916
    te_net: 0.06712731830199016
    strouhal: 0.6980483598481727
    t_steady: 4.0
    joint_power_peak: 10.477906775263516
    tail_amplitude: 0.7058455339987589
    turn_rate: 0.00024355021866140358
    converged: true
    cycles: 4
    frequency: 1.0
provenance:
  command: 'swimmer study acceleration --out out/studies --no-progress  # run acceleration/run05'
  seed: 5
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.754110174215349
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 57.51
