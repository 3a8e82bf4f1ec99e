gait:
  gait: exponential
  period: 1.0
  ramp_time: 1.0
  wavelength: 1.622222222222222
  offset: 0.0
  amplitude: 0.047619047619047616
  exponent: 2.440944881889764
metrics:
  steady:
    speed: 0.7065229068168464
    power_abs: 2.8387240044562976
    power_net: 1.643066274459397
    te_abs: 0.24888749512377026
    te_net: 0.4300026832753944
    strouhal: 0.4847052065782507
    t_steady: 7.0
    joint_power_peak: 1.0781323691625442
    tail_amplitude: 0.3424553315009257
    turn_rate: 0.00029539347568291463
    converged: true
    cycles: 7
    frequency: 1.0
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/ga_v0.70_r08'
  seed: 3008
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.24888749512377026
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 81.2
