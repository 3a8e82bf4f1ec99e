gait:
  gait: spline
  period: 1.0000332377874734
  ramp_time: 1.0
  wavelength: 1.1302175218383377
  offset: 0.0
  nodes:
  - 0.26990116567803246
  - 0.06007311980361302
  - 0.19384039636568914
  - 0.4049619650356715
  - 0.22374309605441936
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.8000036405457169
    power_abs: 3.613784365300428
    power_net: 1.9134583887709193
    te_abs: 0.22137558849038008
    te_net: 0.4180930430682566
    strouhal: 0.43877619546597163
    t_steady: .nan
    joint_power_peak: 1.8617697358333118
    tail_amplitude: 0.3510342209706166
    turn_rate: 2.660136917655664e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 4.298008452633427e-08
    power_abs_total: 2.110044422243886
    frequency: 0.9999667633172403
problem: null
provenance:
  command: 'swimmer study parameterizations --out /work/rerun/studies --no-progress  # run parameterizations/spline-a_v0.80'
  seed: 11001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.22137558849038658
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 46.8
