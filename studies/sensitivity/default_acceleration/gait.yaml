gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.5366391432033203
  wavelength: 1.3194848598524545
  offset: 0.0
  nodes:
  - 0.42725873480224524
  - 0.3103927521741794
  - 0.4894768302301707
  - 0.5871046974042998
  - 0.07176455914193512
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.7522867817409723
    accel_peak: 3.2542993624244203
    window_speed_peak: 1.1284395469059105
    window_speed_end: 1.1284301726114585
    window_power_avg: 21.249500348795767
    window_power_peak: 36.99341723489969
    window_joint_power_peak: 9.979509352075517
  steady:
    speed: 1.0242874441212488
    power_abs: 23.40416087783415
    power_net: 15.361485843628653
    te_abs: 0.04376518557823371
    te_net: 0.06667893031624174
    strouhal: 0.683516565655716
    t_steady: .nan
    joint_power_peak: 10.5807644684275
    tail_amplitude: 0.7001174360500271
    turn_rate: 1.556076136000062e-10
    converged: true
    cycles: 4.5
    status: limit_cycle
    residual: 4.743317931855831e-10
    power_abs_total: 16.030209275639915
    frequency: 1.0
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/default_acceleration'
  seed: 5001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 0.7522867817409723
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 16.76
