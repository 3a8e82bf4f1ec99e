gait:
  gait: exponential
  period: 1.0000000000001066
  ramp_time: 1.0
  wavelength: 1.4933333333088323
  offset: 0.0
  amplitude: 0.04073912863052049
  exponent: 2.7023397920059553
metrics:
  steady:
    speed: 0.6999999999118027
    power_abs: 2.587144069075431
    power_net: 1.424144496316813
    te_abs: 0.27056861976842367
    te_net: 0.4915231577428936
    strouhal: 0.4824250511084982
    t_steady: .nan
    joint_power_peak: 1.004843159372335
    tail_amplitude: 0.33769753573343614
    turn_rate: 1.8438858859907404e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 3.9727085411377955e-08
    power_abs_total: 1.4516553582997274
    frequency: 0.9999999999998934
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.70_r02'
  seed: 5002
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.27056861969063617
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 13.68
