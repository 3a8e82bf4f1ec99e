gait:
  gait: spline
  period: 1.814717784990372
  ramp_time: 1.0
  wavelength: 1.4610468234341294
  offset: 0.0
  nodes:
  - 0.07724953480169425
  - 5.59346388881394e-06
  - 0.005689474237198829
  - 0.03446727524199767
  - 0.4728367774329404
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.20000414192580973
    power_abs: 0.027868336563085964
    power_net: 0.01147302517584418
    te_abs: 7.176752063154448
    te_net: 17.43255495916695
    strouhal: 0.34240331556824766
    t_steady: .nan
    joint_power_peak: 0.02261616837185011
    tail_amplitude: 0.12427565092960516
    turn_rate: -2.0318832293729684e-07
    converged: true
    cycles: 6.6875
    status: limit_cycle
    residual: 6.933742601886943e-07
    power_abs_total: 0.02388909111227926
    frequency: 0.5510498702724211
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/absolute_v0.20'
  seed: 1001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 7.176752063154554
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.2
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 56.61
