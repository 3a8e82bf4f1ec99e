gait:
  gait: exponential
  period: 1.36887795777688
  ramp_time: 1.0
  wavelength: 1.3450400913872838
  offset: 0.0
  amplitude: 0.00010920562972963962
  exponent: 9.313309749421874
metrics:
  steady:
    speed: 0.3004634129239571
    power_abs: 0.10478833490107316
    power_net: 0.04156200090747834
    te_abs: 2.8673364569406856
    te_net: 7.229281708376416
    strouhal: 0.3539962376601765
    t_steady: .nan
    joint_power_peak: 0.06314582551307465
    tail_amplitude: 0.14559785360490823
    turn_rate: 3.768808284309424e-08
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 1.0422607011691109e-07
    power_abs_total: 0.07830506115204681
    frequency: 0.7305253140492126
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.30_r02'
  seed: 2
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.8673364569406856
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 23.13
