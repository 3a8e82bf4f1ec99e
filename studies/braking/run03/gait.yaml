gait:
  gait: braking
  period: 1.2054674130969594
  ramp_time: 1.0
  nodes:
  - 1.0930912623881932
  - 0.7241985051977634
  - 0.6268957067344085
  - 1.1149455914549324
  - 0.8000659813075788
  wavenumber: -1.6979416536225442
  spline_bc: not-a-knot
metrics:
  maneuver:
    decel_avg: 0.7956958878672907
    start_speed: 0.7999993426881081
    end_speed: 0.004303454820817395
    min_forward_velocity: 0.000639475143869742
    heading_change: 0.13059291530717576
    joint_power_peak: 8.78747364215625
    power_avg: 10.703597307803454
    stop_distance: 0.2629201815681188
    hold_power_peak: 4.511919814514449
problem: null
provenance:
  command: 'swimmer study braking --out /work/rerun/studies --no-progress  # run braking/run03'
  seed: 3
  algorithm: pso
  budget:
    population: 100
    iterations: 100
    evaluations: 10000
  fitness: 0.7956958878672907
  objective: braking
  parameterization: braking
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 153.57
