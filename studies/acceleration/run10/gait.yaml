gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.924936179110882
  wavelength: 1.3004226895032451
  offset: 0.0
  nodes:
  - 0.5640009539288147
  - 0.34475986497772665
  - 0.5883532051075093
  - 0.5576285101278162
  - 0.14761240295548317
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.7530324350580107
    accel_peak: 2.751284569170203
    window_speed_peak: 1.1320734757723308
    window_speed_end: 1.129548652587016
    window_power_avg: 20.607018703079873
    window_power_peak: 45.99261206796914
    window_joint_power_peak: 9.999978771272033
  steady:
    speed: 1.0150519010013084
    power_abs: 27.684523035247388
    power_net: 16.20540468001631
    te_abs: 0.0366649589631349
    te_net: 0.06263662778215093
    strouhal: 0.7066568866056864
    t_steady: 4.0
    joint_power_peak: 10.801668807520997
    tail_amplitude: 0.7172934161047679
    turn_rate: 0.00039718723774062603
    converged: true
    cycles: 4
    frequency: 1.0
provenance:
  command: 'swimmer study acceleration --out out/studies --no-progress  # run acceleration/run10'
  seed: 10
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.7530324350580107
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 63.69
