gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.4801270552056511
  wavelength: 1.329524576657566
  offset: 0.0
  nodes:
  - 0.3641927752015169
  - 0.30867960496743113
  - 0.4671459681612517
  - 0.6066416699130995
  - 0.0966776220620627
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.7582287017316416
    accel_peak: 3.5243483663147024
    window_speed_peak: 1.1390771142558784
    window_speed_end: 1.1373430525974624
    window_power_avg: 21.600238463121006
    window_power_peak: 38.06543982990961
    window_joint_power_peak: 9.984148365264653
  steady:
    speed: 1.009238147966258
    power_abs: 22.585185397375398
    power_net: 15.213811014242534
    te_abs: 0.04468584739107524
    te_net: 0.06633697152024903
    strouhal: 0.7028274926172015
    t_steady: .nan
    joint_power_peak: 10.345453645682717
    tail_amplitude: 0.7093203169887533
    turn_rate: 6.266460614301472e-11
    converged: true
    cycles: 4.5
    status: limit_cycle
    residual: 2.0427787687776868e-10
    power_abs_total: 15.729647413729616
    frequency: 1.0
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/strip_acceleration'
  seed: 5001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 0.7582287017316416
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 25.1
