gait:
  gait: exponential
  period: 1.0000055999014408
  ramp_time: 1.0
  wavelength: 1.4926198652649505
  offset: 0.0
  amplitude: 0.040813680277176655
  exponent: 2.6996964719229535
metrics:
  steady:
    speed: 0.7000062901831785
    power_abs: 2.587364319779632
    power_net: 1.422274569386679
    te_abs: 0.2705480186272332
    te_net: 0.4921738075405785
    strouhal: 0.4822579538394505
    t_steady: .nan
    joint_power_peak: 1.005462872424493
    tail_amplitude: 0.3375854916133789
    turn_rate: 1.9144055690745703e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 4.014149273816762e-08
    power_abs_total: 1.4499072683692409
    frequency: 0.9999944001299179
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.70_r04'
  seed: 1004
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2705480186272332
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 23.49
