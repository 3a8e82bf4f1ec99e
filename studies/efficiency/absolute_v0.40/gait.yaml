gait:
  gait: spline
  period: 1.0000203317697245
  ramp_time: 1.0
  wavelength: 1.4397567260593545
  offset: 0.0
  nodes:
  - 0.07398355061044476
  - 0.002509516583874819
  - 0.0030919510613842773
  - 0.059702225231056824
  - 0.4903977710020212
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.4000001491584528
    power_abs: 0.231762544235535
    power_net: 0.10809582658418057
    te_abs: 1.725905065798474
    te_net: 3.7004217627860885
    strouhal: 0.35788669350035796
    t_steady: .nan
    joint_power_peak: 0.1816605380855945
    tail_amplitude: 0.1431576413709899
    turn_rate: 6.7060930566544915e-09
    converged: true
    cycles: 6.6875
    status: limit_cycle
    residual: 1.6389951679671784e-08
    power_abs_total: 0.19334054504102444
    frequency: 0.999979668643648
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/absolute_v0.40'
  seed: 3001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 1.7259050657984738
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.4
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 56.89
