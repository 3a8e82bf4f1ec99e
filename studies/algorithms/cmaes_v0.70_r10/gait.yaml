gait:
  gait: exponential
  period: 1.0000000000000895
  ramp_time: 1.0
  wavelength: 1.4933333333246857
  offset: 0.0
  amplitude: 0.04073912862812808
  exponent: 2.702339792049686
metrics:
  steady:
    speed: 0.69999999990575
    power_abs: 2.5871440689460545
    power_net: 1.4241444962377388
    te_abs: 0.2705686197796146
    te_net: 0.49152315776593497
    strouhal: 0.48242505110106415
    t_steady: .nan
    joint_power_peak: 1.0048431593148914
    tail_amplitude: 0.33769753572530653
    turn_rate: 1.8438720567752213e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 3.9727063364543174e-08
    power_abs_total: 1.4516553582321159
    frequency: 0.9999999999999105
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.70_r10'
  seed: 5010
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2705686196907841
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 15.03
