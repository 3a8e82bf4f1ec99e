gait:
  gait: exponential
  period: 1.0000598835116408
  ramp_time: 1.0
  wavelength: 1.4765890687651704
  offset: 0.0
  amplitude: 0.04123350494134385
  exponent: 2.7103042279793153
metrics:
  steady:
    speed: 0.7000015929317454
    power_abs: 2.6391878378438287
    power_net: 1.4520377785695011
    te_abs: 0.2652337142867537
    te_net: 0.48208221801320034
    strouhal: 0.4878852423568543
    t_steady: 7.000419184581485
    joint_power_peak: 1.0299259264563818
    tail_amplitude: 0.34154089826134126
    turn_rate: 0.00018184659001384517
    converged: true
    cycles: 7
    frequency: 0.9999401200741794
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/pso_v0.70_r04'
  seed: 1004
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2652337142867537
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 73.35
