gait:
  gait: spline
  period: 1.0000040459529043
  ramp_time: 1.0
  wavelength: 1.1487901138599013
  offset: 0.0
  nodes:
  - 0.2944269052318339
  - 0.05134848839827806
  - 0.19745181794716998
  - 0.3999510318694859
  - 0.22879980128502322
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.8000044848151763
    power_abs: 3.6500019633799785
    power_net: 1.9657000130263727
    te_abs: 0.21917919300907862
    te_net: 0.4069819807262946
    strouhal: 0.4410211781020411
    t_steady: 7.00002832167033
    joint_power_peak: 1.8928249795999905
    tail_amplitude: 0.3528203478688411
    turn_rate: 5.128970701699817e-06
    converged: true
    cycles: 7
    frequency: 0.9999959540634654
provenance:
  command: 'swimmer study parameterizations --out studies  # run parameterizations/spline-a_v0.80'
  seed: 11001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.21917919300907862
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 122.1
