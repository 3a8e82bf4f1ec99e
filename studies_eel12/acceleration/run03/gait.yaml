gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.7163362539100634
  wavelength: 1.040612846588575
  offset: 0.0
  nodes:
  - 0.28295988095341357
  - 0.28680317832008234
  - 0.7568446561648347
  - 0.46940216542799823
  - 0.11344637183066054
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.7841017252365873
    accel_peak: 6.2307667891704535
    window_speed_peak: 1.1767154523704653
    window_speed_end: 1.1761525878548809
    window_power_avg: 18.65142675566194
    window_power_peak: 33.287910427963766
    window_joint_power_peak: 9.975935989258668
  steady:
    speed: 0.7276062124590259
    power_abs: 22.471882606245764
    power_net: 14.921806486760149
    te_abs: 0.03237851608644473
    te_net: 0.04876126849015351
    strouhal: 1.044682613174937
    t_steady: .nan
    joint_power_peak: 9.989529352250475
    tail_amplitude: 0.7601175593940135
    turn_rate: -4.269334885620424e-12
    converged: true
    cycles: 4.25
    status: limit_cycle
    residual: 1.3457303800179969e-11
    frequency: 1.0
problem: null
provenance:
  command: 'swimmer study acceleration --budget acceleration=100x100x3 --robot config/robots/eel12.yaml
    --out studies_eel12 --no-progress  # run acceleration/run03'
  seed: 3
  algorithm: pso
  budget:
    population: 100
    iterations: 100
    evaluations: 10000
  fitness: 0.7841017252365873
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 12.04
