gait:
  gait: braking
  period: 1.104167130870713
  ramp_time: 1.0
  nodes:
  - 0.037948204328245326
  - 0.05706253707784929
  - 1.4068852720744984
  - 1.252187767137267
  - 1.4772307278376628
  wavenumber: -2.2516934175041126
  spline_bc: not-a-knot
metrics:
  maneuver:
    decel_avg: 0.797166437772426
    start_speed: 0.801523398153545
    end_speed: 0.004356960381119006
    min_forward_velocity: 0.00021865328371464192
    heading_change: 0.17564679030818775
    joint_power_peak: 9.875843059637832
    power_avg: 14.108521169388219
    stop_distance: 0.25361640597948204
provenance:
  command: 'swimmer study braking --out studies --no-progress  # run braking/run03'
  seed: 3
  algorithm: pso
  budget:
    population: 100
    iterations: 100
    evaluations: 10000
  fitness: 0.797166437772426
  objective: braking
  parameterization: braking
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 145.08
