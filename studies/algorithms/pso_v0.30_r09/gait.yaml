gait:
  gait: exponential
  period: 1.378128821047509
  ramp_time: 1.0
  wavelength: 1.1150516236180124
  offset: 0.0
  amplitude: 7.711233517401997e-05
  exponent: 9.833814909683511
metrics:
  steady:
    speed: 0.30039696807721994
    power_abs: 0.10811257772223311
    power_net: 0.04263847833150871
    te_abs: 2.778557078243117
    te_net: 7.045208455650598
    strouhal: 0.3645725970448764
    t_steady: 16.537545852570105
    joint_power_peak: 0.06809418055014073
    tail_amplitude: 0.15092784888393718
    turn_rate: -3.700536011869622e-05
    converged: true
    cycles: 12
    frequency: 0.7256215708774634
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/pso_v0.30_r09'
  seed: 9
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.778557078243117
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 331.35
