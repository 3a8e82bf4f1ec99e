gait:
  gait: exponential
  period: 1.3043140170327745
  ramp_time: 1.0
  wavelength: 1.220524576438427
  offset: 0.0
  amplitude: 6.9788159149981e-05
  exponent: 9.782954435698677
metrics:
  steady:
    speed: 0.3002892918158665
    power_abs: 0.10404168139116723
    power_net: 0.035893284649083375
    te_abs: 2.8862402817853727
    te_net: 8.366169180438467
    strouhal: 0.3422285370487631
    t_steady: .nan
    joint_power_peak: 0.065074457434466
    tail_amplitude: 0.13404117556437328
    turn_rate: 1.7629383802385658e-07
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 4.4942731207508234e-07
    power_abs_total: 0.07547651513630865
    frequency: 0.7666865393925091
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.30_r05'
  seed: 5
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.8862402817853727
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 20.64
