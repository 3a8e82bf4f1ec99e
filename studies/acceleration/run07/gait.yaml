gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.5138100563309179
  wavelength: 1.3125638848759609
  offset: 0.0
  nodes:
  - 0.44077817123602
  - 0.30680961197221934
  - 0.4919325379234958
  - 0.5956924055017435
  - 0.09324012392554154
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.7548283881084753
    accel_peak: 3.338413024361704
    window_speed_peak: 1.132242582162713
    window_speed_end: 1.132242582162713
    window_power_avg: 21.382716857298306
    window_power_peak: 36.66185302743289
    window_joint_power_peak: 9.99997743607977
  steady:
    speed: 1.0157386502736805
    power_abs: 23.142218046133053
    power_net: 15.1553142483348
    te_abs: 0.0438911537454555
    te_net: 0.06702194580922566
    strouhal: 0.6951520964347611
    t_steady: 4.0
    joint_power_peak: 10.509571241452864
    tail_amplitude: 0.7060928521675636
    turn_rate: 0.00027071636486442063
    converged: true
    cycles: 4
    frequency: 1.0
provenance:
  command: 'swimmer study acceleration --out out/studies --no-progress  # run acceleration/run07'
  seed: 7
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.7548283881084753
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 71.27
