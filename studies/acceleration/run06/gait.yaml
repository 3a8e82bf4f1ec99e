gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.898491629138193
  wavelength: 1.3088744130165824
  offset: 0.0
  nodes:
  - 0.5630601950515599
  - 0.31456341627442247
  - 0.574402961458584
  - 0.5517140531806716
  - 0.13536712372124945
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.7520478970123571
    accel_peak: 2.6636137573412073
    window_speed_peak: 1.1304673803989256
    window_speed_end: 1.1280718455185357
    window_power_avg: 20.204353968002902
    window_power_peak: 43.64278962612043
    window_joint_power_peak: 9.99928178426618
  steady:
    speed: 1.0268949188180638
    power_abs: 26.582476455218007
    power_net: 16.075777350528828
    te_abs: 0.03863052114606461
    te_net: 0.06387839893691256
    strouhal: 0.6907855255816444
    t_steady: 4.0
    joint_power_peak: 10.895094780447366
    tail_amplitude: 0.7093641462128563
    turn_rate: 0.0004976877010934855
    converged: true
    cycles: 4
    frequency: 1.0
provenance:
  command: 'swimmer study acceleration --out out/studies --no-progress  # run acceleration/run06'
  seed: 6
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.7520478970123571
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 82.2
