gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.6553480794873934
  wavelength: 1.0399489673159779
  offset: 0.0
  nodes:
  - 0.27086765408120167
  - 0.2667335689112573
  - 0.7533778495763359
  - 0.45715679100871426
  - 0.12350600050081859
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.7834767265845625
    accel_peak: 5.975621364552457
    window_speed_peak: 1.1774481848579397
    window_speed_end: 1.1752150898768436
    window_power_avg: 18.49854568435281
    window_power_peak: 32.88560133912998
    window_joint_power_peak: 9.977003874367098
  steady:
    speed: 0.7363569568110496
    power_abs: 22.163286773788588
    power_net: 14.80460576569517
    te_abs: 0.03322417673546065
    te_net: 0.04973836983334713
    strouhal: 1.0134746851697602
    t_steady: .nan
    joint_power_peak: 10.00622793577098
    tail_amplitude: 0.7462791349766412
    turn_rate: -1.0890746637848281e-11
    converged: true
    cycles: 4.25
    status: limit_cycle
    residual: 3.454195092897761e-11
    frequency: 1.0
problem: null
provenance:
  command: 'swimmer study acceleration --budget acceleration=100x100x3 --robot config/robots/eel12.yaml
    --out studies_eel12 --no-progress  # run acceleration/run02'
  seed: 2
  algorithm: pso
  budget:
    population: 100
    iterations: 100
    evaluations: 10000
  fitness: 0.7834767265845625
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 9.92
