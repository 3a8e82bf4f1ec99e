gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.9042818337498014
  wavelength: 1.3076001231429502
  offset: 0.0
  nodes:
  - 0.5537823923304455
  - 0.31851828965986795
  - 0.5764669731543117
  - 0.5534622475020539
  - 0.1417802992004885
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.752438929279822
    accel_peak: 2.687093510441337
    window_speed_peak: 1.130852807524569
    window_speed_end: 1.128658393919733
    window_power_avg: 20.236705821392672
    window_power_peak: 43.8323779449317
    window_joint_power_peak: 9.997809590682788
  steady:
    speed: 1.024085647689988
    power_abs: 26.717110209254912
    power_net: 16.089226705670132
    te_abs: 0.03833070416931696
    te_net: 0.06365039578496845
    strouhal: 0.6952224255736804
    t_steady: 4.0
    joint_power_peak: 10.872624120114782
    tail_amplitude: 0.711967307982227
    turn_rate: 0.0004656721192694002
    converged: true
    cycles: 4
    frequency: 1.0
provenance:
  command: 'swimmer study acceleration --out out/studies --no-progress  # run acceleration/run03'
  seed: 3
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.752438929279822
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 34.02
