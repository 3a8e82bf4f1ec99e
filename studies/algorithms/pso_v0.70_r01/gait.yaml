gait:
  gait: exponential
  period: 1.0000344489019684
  ramp_time: 1.0
  wavelength: 1.4862565770998366
  offset: 0.0
  amplitude: 0.04134687372379057
  exponent: 2.681425888370605
metrics:
  steady:
    speed: 0.7000038722242805
    power_abs: 2.588089294839026
    power_net: 1.4071203172854625
    te_abs: 0.2704712985058807
    te_net: 0.4974726493713691
    strouhal: 0.48099635736136376
    t_steady: .nan
    joint_power_peak: 1.010029905949283
    tail_amplitude: 0.3367109116003437
    turn_rate: 2.088004662373369e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 4.256192168914777e-08
    power_abs_total: 1.4354584392255783
    frequency: 0.9999655522847176
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.70_r01'
  seed: 1001
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2704712985058807
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 15.99
