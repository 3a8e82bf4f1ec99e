gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.5102032989500701
  wavelength: 1.3007078865076296
  offset: 0.0
  nodes:
  - 0.446659936088597
  - 0.30370237397611316
  - 0.4927048463249103
  - 0.5976399358173059
  - 0.08516748279772295
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.754785844996809
    accel_peak: 3.3250602534696463
    window_speed_peak: 1.1321787674952135
    window_speed_end: 1.1321787674952135
    window_power_avg: 21.28731778964489
    window_power_peak: 36.113661256168164
    window_joint_power_peak: 9.999953044060721
  steady:
    speed: 1.0175397214757933
    power_abs: 22.97143872848256
    power_net: 15.01809235923612
    te_abs: 0.04429586381170517
    te_net: 0.06775425913864531
    strouhal: 0.689924901370493
    t_steady: 4.0
    joint_power_peak: 10.525489721836982
    tail_amplitude: 0.7020259919797456
    turn_rate: 0.0002822846460824313
    converged: true
    cycles: 4
    frequency: 1.0
provenance:
  command: 'swimmer study acceleration --out out/studies --no-progress  # run acceleration/run08'
  seed: 8
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.754785844996809
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 60.38
