gait:
  gait: exponential
  period: 1.0000898780090837
  ramp_time: 1.0
  wavelength: 1.4721793047732676
  offset: 0.0
  amplitude: 0.04218290513209108
  exponent: 2.654492941266542
metrics:
  steady:
    speed: 0.7000601675475369
    power_abs: 2.5745478164106634
    power_net: 1.3775155134997223
    te_abs: 0.27191577607734396
    te_net: 0.5082049245085892
    strouhal: 0.47850320059581675
    t_steady: .nan
    joint_power_peak: 1.013297882102875
    tail_amplitude: 0.33501113820926753
    turn_rate: -3.866829435019718e-11
    converged: true
    cycles: 5.75
    status: limit_cycle
    residual: 1.2579251144488875e-09
    power_abs_total: 1.4031291570172357
    frequency: 0.9999101300682469
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/rod_exponential_v0.70'
  seed: 1001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 0.27191577607734396
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 31.57
