gait:
  gait: exponential
  period: 1.0000051066372249
  ramp_time: 1.0
  wavelength: 1.4841395308282528
  offset: 0.0
  amplitude: 0.041304233490807286
  exponent: 2.684392633366534
metrics:
  steady:
    speed: 0.7000033118051987
    power_abs: 2.5877611521254864
    power_net: 1.4059949458789145
    te_abs: 0.27050537922723017
    te_net: 0.4978704325054406
    strouhal: 0.48113053282859614
    t_steady: .nan
    joint_power_peak: 1.010603569908021
    tail_amplitude: 0.33679468627011644
    turn_rate: 1.5954342550192208e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 4.181526015334074e-08
    power_abs_total: 1.4337151456102657
    frequency: 0.9999948933888527
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.70_r05'
  seed: 1005
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.27050537922723017
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 18.47
