gait:
  gait: exponential
  period: 1.3204595558418697
  ramp_time: 1.0
  wavelength: 1.2868152374342978
  offset: 0.0
  amplitude: 6.70365789990733e-05
  exponent: 9.847796980577463
metrics:
  steady:
    speed: 0.300341092642775
    power_abs: 0.10308043675071905
    power_net: 0.03849181183978445
    te_abs: 2.913657548513248
    te_net: 7.802726821301453
    strouhal: 0.34755679588550353
    t_steady: .nan
    joint_power_peak: 0.06374057784827088
    tail_amplitude: 0.13783694694450482
    turn_rate: 1.116377785291192e-07
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 2.861305844927262e-07
    power_abs_total: 0.07714032772590616
    frequency: 0.7573121006060969
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.30_r08'
  seed: 8
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.913657548513248
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 24.56
