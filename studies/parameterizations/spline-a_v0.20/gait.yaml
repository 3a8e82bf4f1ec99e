gait:
  gait: spline
  period: 1.8391078662457756
  ramp_time: 1.0
  wavelength: 1.4665228119578557
  offset: 0.0
  nodes:
  - 0.08248607926098923
  - 0.00017903852413447743
  - 0.01004798196157298
  - 0.03253761420808071
  - 0.5073226856135438
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.20000961247025353
    power_abs: 0.02942156189020005
    power_net: 0.012704997422784381
    te_abs: 6.798062360410383
    te_net: 15.742593706596766
    strouhal: 0.35504351144639423
    t_steady: 23.908402261195082
    joint_power_peak: 0.023148961170659302
    tail_amplitude: 0.13059893954255694
    turn_rate: -2.585797640754617e-06
    converged: true
    cycles: 13
    frequency: 0.5437418970108203
provenance:
  command: 'swimmer study parameterizations --out studies  # run parameterizations/spline-a_v0.20'
  seed: 9001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 6.798062360410374
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.2
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 348.08
