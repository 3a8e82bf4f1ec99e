gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.5318356309896936
  wavelength: 1.3114430761986748
  offset: 0.0
  nodes:
  - 0.293134669392479
  - 0.314085469497735
  - 0.47721711794469435
  - 0.5943822500256318
  - 0.07786522983583334
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.7508320892707877
    accel_peak: 3.244259817142526
    window_speed_peak: 1.1262481339061816
    window_speed_end: 1.1262481339061816
    window_power_avg: 21.157120515736437
    window_power_peak: 36.40627742135683
    window_joint_power_peak: 9.965933770035033
  steady:
    speed: 1.0173177958057937
    power_abs: 23.185083924604506
    power_net: 15.394511217221174
    te_abs: 0.04387811573656606
    te_net: 0.0660831501209187
    strouhal: 0.6922004333978312
    t_steady: .nan
    joint_power_peak: 10.50618539323811
    tail_amplitude: 0.7041878191600968
    turn_rate: 2.998794927655535e-10
    converged: true
    cycles: 4.5
    status: limit_cycle
    residual: 8.660766135215266e-10
    power_abs_total: 15.996331992962622
    frequency: 1.0
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/rod_acceleration'
  seed: 5001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 0.7508320892707877
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 22.34
