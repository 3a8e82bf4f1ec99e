gait:
  gait: exponential
  period: 1.0
  ramp_time: 1.0
  wavelength: 1.4444444444444442
  offset: 0.0
  amplitude: 0.06349206349206349
  exponent: 2.047244094488189
metrics:
  steady:
    speed: 0.7040538973922775
    power_abs: 2.923236324814425
    power_net: 1.2965570767005823
    te_abs: 0.2408474099120169
    te_net: 0.5430180514566477
    strouhal: 0.46004959202877643
    t_steady: .nan
    joint_power_peak: 1.1739189862355381
    tail_amplitude: 0.3238997082615873
    turn_rate: 5.367747541416834e-08
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 1.559572111264153e-07
    power_abs_total: 1.3846699659823085
    frequency: 1.0
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/ga_v0.70_r09'
  seed: 3009
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2408474099120169
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 10.41
