gait:
  gait: exponential
  period: 1.0000049152165391
  ramp_time: 1.0
  wavelength: 1.486861620807158
  offset: 0.0
  amplitude: 0.04142952713160795
  exponent: 2.695545864745359
metrics:
  steady:
    speed: 0.700057383836922
    power_abs: 2.6399023608795735
    power_net: 1.4564042972714124
    te_abs: 0.26518305912029033
    te_net: 0.48067517045128627
    strouhal: 0.48703894214339605
    t_steady: 7.000034406515773
    joint_power_peak: 1.0272578058199624
    tail_amplitude: 0.34095688353228365
    turn_rate: 0.00019191126901874702
    converged: true
    cycles: 7
    frequency: 0.9999950848076201
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x3 --out out/studies --no-progress  #
    run algorithms/pso_v0.70_r01'
  seed: 1001
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.26518305912029033
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 92.87
