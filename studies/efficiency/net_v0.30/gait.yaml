gait:
  gait: spline
  period: 1.7953372151317073
  ramp_time: 1.0
  wavelength: 0.5895587005679729
  offset: 0.0
  nodes:
  - 5.414540068026893e-05
  - 0.1939458264337746
  - 0.3584120242761047
  - 0.6557082378461287
  - 0.8535300667008288
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.30000846736679887
    power_abs: 0.7375017741243549
    power_net: 0.009126209226316776
    te_abs: 0.40679016362096576
    te_net: 32.87328395909224
    strouhal: 0.4036479706188082
    t_steady: .nan
    joint_power_peak: 0.30549258581694444
    tail_amplitude: 0.21741140320643434
    turn_rate: 2.560534275333804e-07
    converged: true
    cycles: 4.5
    status: limit_cycle
    residual: 6.903820237822925e-07
    power_abs_total: 0.060799728079887684
    frequency: 0.5569984243470602
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/net_v0.30'
  seed: 12001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 32.87328395909242
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.3
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 90.27
