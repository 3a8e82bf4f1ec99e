gait:
  gait: spline
  period: 1.0000321220490362
  ramp_time: 1.0
  wavelength: 1.1372593625078797
  offset: 0.0
  nodes:
  - 0.2859208407554078
  - 0.054736753485147754
  - 0.19557398474008847
  - 0.4045896486166619
  - 0.22764272031262311
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.8000033259138247
    power_abs: 3.6476873305389703
    power_net: 1.9583151023008811
    te_abs: 0.2193179550275815
    te_net: 0.4085161397028893
    strouhal: 0.44141665695345655
    t_steady: 7.000224854343253
    joint_power_peak: 1.8945480326645492
    tail_amplitude: 0.35314613708968595
    turn_rate: -5.319786219689596e-06
    converged: true
    cycles: 7
    frequency: 0.9999678789827566
provenance:
  command: 'swimmer study efficiency --work absolute --out out/studies --no-progress  # run efficiency/absolute_v0.80'
  seed: 7001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.21931795502758125
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 111.43
