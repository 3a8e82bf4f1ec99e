gait:
  gait: spline-ap
  period: 1.0001378540864647
  ramp_time: 1.0
  nodes:
  - 0.2163597510862792
  - 0.3849046477361234
  - 0.16113992001872496
  - 0.14434040205199986
  - 0.2967920671545386
  phase_nodes:
  - 1.0445154323469665
  - 2.2577341122796355
  - 3.0510688412082425
  - 4.111518875500684
  - 6.230243215373129
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.800068452115008
    power_abs: 3.5176565384167175
    power_net: 1.9220374272546685
    te_abs: 0.22744359586485252
    te_net: 0.41626059970007
    strouhal: 0.069555337182147
    t_steady: 7.0009649786052535
    joint_power_peak: 1.4901424916573909
    tail_amplitude: 0.05565670240198285
    turn_rate: -4.856951382467245e-05
    converged: true
    cycles: 7
    frequency: 0.9998621649146651
provenance:
  command: 'swimmer study parameterizations --out studies  # run parameterizations/spline-ap_v0.80'
  seed: 8001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.22744359586485224
  objective: efficiency
  parameterization: spline-ap
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 136.37
