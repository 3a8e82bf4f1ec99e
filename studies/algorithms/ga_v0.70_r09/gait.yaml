gait:
  gait: exponential
  period: 1.0
  ramp_time: 1.0
  wavelength: 1.7111111111111108
  offset: 0.0
  amplitude: 0.03968253968253968
  exponent: 2.677165354330709
metrics:
  steady:
    speed: 0.7002047491909089
    power_abs: 2.749943533366952
    power_net: 1.7291033310059714
    te_abs: 0.2546251370963964
    te_net: 0.4049525188199934
    strouhal: 0.4919427564183828
    t_steady: 7.0
    joint_power_peak: 0.9965348290945463
    tail_amplitude: 0.34446065437421813
    turn_rate: 0.000296302651608904
    converged: true
    cycles: 7
    frequency: 1.0
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/ga_v0.70_r09'
  seed: 3009
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2546251370963964
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 79.55
