gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.9197087624520769
  wavelength: 1.2955770198348995
  offset: 0.0
  nodes:
  - 0.5538589772122836
  - 0.3339170190976743
  - 0.5840582922146554
  - 0.5578894644686375
  - 0.14232961489451457
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.7529460581575661
    accel_peak: 2.6934971133472914
    window_speed_peak: 1.129790336842103
    window_speed_end: 1.1294190872363492
    window_power_avg: 20.360911800202775
    window_power_peak: 44.42574022577367
    window_joint_power_peak: 9.999480679427926
  steady:
    speed: 1.019588723382321
    power_abs: 27.17231194404845
    power_net: 16.059974392270846
    te_abs: 0.03752307589732502
    te_net: 0.06348632310852355
    strouhal: 0.6995083147700751
    t_steady: 4.0
    joint_power_peak: 10.798506902771667
    tail_amplitude: 0.7132107896517397
    turn_rate: 0.00042842244990859424
    converged: true
    cycles: 4
    frequency: 1.0
provenance:
  command: 'swimmer study acceleration --out out/studies --no-progress  # run acceleration/run04'
  seed: 4
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.7529460581575661
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 58.49
