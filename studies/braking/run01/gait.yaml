gait:
  gait: braking
  period: 1.2225961526419817
  ramp_time: 1.0
  nodes:
  - 1.217192288624361
  - 0.9439715349241666
  - 0.11463792342316323
  - 0.029644274917858482
  - 1.4389735719875794
  wavenumber: -1.3916982301380298
  spline_bc: not-a-knot
metrics:
  maneuver:
    decel_avg: 0.7961546187261243
    start_speed: 0.7999993426881081
    end_speed: 0.0038447239619839235
    min_forward_velocity: 0.00016134199967621958
    heading_change: 0.19293952257165342
    joint_power_peak: 5.298674629933228
    power_avg: 8.373488902792849
    stop_distance: 0.2569224305643746
    hold_power_peak: 4.253958029090699
problem: null
provenance:
  command: 'swimmer study braking --out /work/rerun/studies --no-progress  # run braking/run01'
  seed: 1
  algorithm: pso
  budget:
    population: 100
    iterations: 100
    evaluations: 10000
  fitness: 0.7961546187261243
  objective: braking
  parameterization: braking
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 151.8
