gait:
  gait: braking
  period: 1.225004385787185
  ramp_time: 1.0
  nodes:
  - 0.9283761963011333
  - 0.6906858577668146
  - 0.6894134677654192
  - 1.1784445789991767
  - 0.7735935807582984
  wavenumber: -1.7220659001617398
  spline_bc: not-a-knot
metrics:
  maneuver:
    decel_avg: 0.7960099424603873
    start_speed: 0.801523398153545
    end_speed: 0.00551345569315779
    min_forward_velocity: 0.0012270289562645658
    heading_change: 0.1435601319371367
    joint_power_peak: 9.067447789176779
    power_avg: 10.926535728463413
    stop_distance: 0.26018580915074196
provenance:
  command: 'swimmer study braking --out studies --no-progress  # run braking/run01'
  seed: 1
  algorithm: pso
  budget:
    population: 100
    iterations: 100
    evaluations: 10000
  fitness: 0.7960099424603873
  objective: braking
  parameterization: braking
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 108.91
