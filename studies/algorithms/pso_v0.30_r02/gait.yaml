gait:
  gait: exponential
  period: 1.370240741582132
  ramp_time: 1.0
  wavelength: 1.2053388386201473
  offset: 0.0
  amplitude: 0.00010135211435741545
  exponent: 9.470164939639567
metrics:
  steady:
    speed: 0.3015678458040987
    power_abs: 0.11034660491559624
    power_net: 0.04330935103469448
    te_abs: 2.7329145834143875
    te_net: 6.963111628306717
    strouhal: 0.36226580821168597
    t_steady: 16.442888898985586
    joint_power_peak: 0.0673281869082531
    tail_amplitude: 0.14969567603431455
    turn_rate: -2.8539893510036226e-05
    converged: true
    cycles: 12
    frequency: 0.7297987642998864
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x3 --out out/studies --no-progress  #
    run algorithms/pso_v0.30_r02'
  seed: 2
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.7329145834143875
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 214.88
