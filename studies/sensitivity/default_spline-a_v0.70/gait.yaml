gait:
  gait: spline
  period: 1.0039653265295205
  ramp_time: 1.0
  wavelength: 1.1303846964012116
  offset: 0.0
  nodes:
  - 0.20678718612625893
  - 0.036630431668973555
  - 0.10030068914920658
  - 0.3451644796645903
  - 0.2855692519685922
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.7000104792522969
    power_abs: 1.9805067575672308
    power_net: 1.0254359239073692
    te_abs: 0.35345018469523404
    te_net: 0.682646728997892
    strouhal: 0.41411396271984935
    t_steady: .nan
    joint_power_peak: 1.1274036112939558
    tail_amplitude: 0.29103359867437173
    turn_rate: 1.678812640189975e-10
    converged: true
    cycles: 6.75
    status: limit_cycle
    residual: 3.1081753684967144e-10
    power_abs_total: 1.2065667422315436
    frequency: 0.9960503351811683
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/default_spline-a_v0.70'
  seed: 3001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 0.3534501846952336
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 32.78
