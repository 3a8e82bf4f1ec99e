gait:
  gait: exponential
  period: 1.0634920634920635
  ramp_time: 1.0
  wavelength: 1.5333333333333332
  offset: 0.0
  amplitude: 0.12698412698412698
  exponent: 1.1811023622047243
metrics:
  steady:
    speed: 0.7040557784028104
    power_abs: 4.045311175539077
    power_net: 1.9582031899182997
    te_abs: 0.17404242785080387
    te_net: 0.3595417380727406
    strouhal: 0.5070702801475444
    t_steady: .nan
    joint_power_peak: 1.5764952996460309
    tail_amplitude: 0.379672793225589
    turn_rate: 3.342886042139618e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 3.591445841726882e-08
    power_abs_total: 2.062240637650956
    frequency: 0.9402985074626866
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/ga_v0.70_r05'
  seed: 3005
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.17404242785080387
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 18.52
