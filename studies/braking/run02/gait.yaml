gait:
  gait: braking
  period: 1.0079937984536635
  ramp_time: 1.0
  nodes:
  - 0.9017764546427409
  - 0.8089786945368908
  - 0.6706731561401008
  - 1.0884546056208646
  - 1.477600882851819
  wavenumber: -2.002465839542269
  spline_bc: not-a-knot
metrics:
  maneuver:
    decel_avg: 0.7968387208770275
    start_speed: 0.801523398153545
    end_speed: 0.004684677276517578
    min_forward_velocity: 1.4670158835681092e-05
    heading_change: -0.11891445815572677
    joint_power_peak: 9.767299509652991
    power_avg: 15.165246310484179
    stop_distance: 0.27367145856840286
provenance:
  command: 'swimmer study braking --out studies --no-progress  # run braking/run02'
  seed: 2
  algorithm: pso
  budget:
    population: 100
    iterations: 100
    evaluations: 10000
  fitness: 0.7968387208770275
  objective: braking
  parameterization: braking
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 195.07
