gait:
  gait: exponential
  period: 1.4406151710245665
  ramp_time: 1.0
  wavelength: 1.2801637278434412
  offset: 0.0
  amplitude: 0.00014537140308024205
  exponent: 9.115996167946767
metrics:
  steady:
    speed: 0.30000309288427524
    power_abs: 0.1105431162960129
    power_net: 0.04955151002574127
    te_abs: 2.7139011721084962
    te_net: 6.0543683275934095
    strouhal: 0.376603350479151
    t_steady: 15.846766881270229
    joint_power_peak: 0.06708701297114188
    tail_amplitude: 0.16276382806266565
    turn_rate: -2.2904012812691144e-05
    converged: true
    cycles: 11
    frequency: 0.6941479030022982
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.30_r08'
  seed: 4008
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.7139011721084962
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 76.12
