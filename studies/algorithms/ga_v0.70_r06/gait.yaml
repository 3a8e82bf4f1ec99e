gait:
  gait: exponential
  period: 1.0634920634920635
  ramp_time: 1.0
  wavelength: 1.7111111111111108
  offset: 0.0
  amplitude: 0.12698412698412698
  exponent: 1.1023622047244095
metrics:
  steady:
    speed: 0.7016299233529878
    power_abs: 4.1800690705824834
    power_net: 2.288727527940277
    te_abs: 0.16785127506403075
    te_net: 0.30655895679483275
    strouhal: 0.5125630980550333
    t_steady: 7.444444444444445
    joint_power_peak: 1.5729046039941041
    tail_amplitude: 0.3824632330560133
    turn_rate: 0.0002939836712356004
    converged: true
    cycles: 7
    frequency: 0.9402985074626866
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/ga_v0.70_r06'
  seed: 3006
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.16785127506403075
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 74.47
