gait:
  gait: braking
  period: 1.0032171049709646
  ramp_time: 1.0
  nodes:
  - 1.145222654718163
  - 0.8366001689440271
  - 0.6351248559747373
  - 1.0138478407352722
  - 1.5700472003683814
  wavenumber: -1.9890866884106337
  spline_bc: not-a-knot
metrics:
  maneuver:
    decel_avg: 0.7943022787426358
    start_speed: 0.7999993426881081
    end_speed: 0.005697063945472321
    min_forward_velocity: 0.00027051427435870645
    heading_change: -0.10576758190916351
    joint_power_peak: 9.120371655216449
    power_avg: 15.246962716515881
    stop_distance: 0.26800427241151903
    hold_power_peak: 4.915307555497544
problem: null
provenance:
  command: 'swimmer study braking --out /work/rerun/studies --no-progress  # run braking/run02'
  seed: 2
  algorithm: pso
  budget:
    population: 100
    iterations: 100
    evaluations: 10000
  fitness: 0.7943022787426358
  objective: braking
  parameterization: braking
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 156.47
