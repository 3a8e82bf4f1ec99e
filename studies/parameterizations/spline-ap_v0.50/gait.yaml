gait:
  gait: spline-ap
  period: 1.0000379476414505
  ramp_time: 1.0
  nodes:
  - 0.5185072953092462
  - 0.13747251843718147
  - 0.014121631638566438
  - 0.015738527412959488
  - 0.16392999243764694
  phase_nodes:
  - 2.6523301829037256
  - 3.7130975328641407
  - 4.529734552915358
  - 6.2441891330718855
  - 0.6120052659502332
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.5000074400916441
    power_abs: 0.5255716611817227
    power_net: 0.24224071452412968
    te_abs: 0.9513592094509078
    te_net: 2.0640933175658964
    strouhal: 0.028580386298658986
    t_steady: 10.000379476414505
    joint_power_peak: 0.34836580762566244
    tail_amplitude: 0.014290948077217881
    turn_rate: 5.196538322047119e-05
    converged: true
    cycles: 10
    frequency: 0.9999620537985183
provenance:
  command: 'swimmer study parameterizations --out studies  # run parameterizations/spline-ap_v0.50'
  seed: 7001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.9513592094509346
  objective: efficiency
  parameterization: spline-ap
  desired_speed: 0.5
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 159.74
