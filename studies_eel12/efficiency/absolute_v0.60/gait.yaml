gait:
  gait: spline
  period: 1.0001386680699955
  ramp_time: 1.0
  wavelength: 0.9555061456033952
  offset: 0.0
  nodes:
  - 0.2167394430175918
  - 0.041749928684033016
  - 0.12572810165725054
  - 0.30002366734569486
  - 0.23855492086313726
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.6000009103427015
    power_abs: 0.7622534957186843
    power_net: 0.4176175949326163
    te_abs: 0.7871409100944768
    te_net: 1.4367232550139877
    strouhal: 0.44221922491215315
    t_steady: .nan
    joint_power_peak: 0.3259722323263774
    tail_amplitude: 0.2653687305860196
    turn_rate: 9.149827038433244e-10
    converged: true
    cycles: 5.75
    status: limit_cycle
    residual: 2.4003116578757658e-09
    frequency: 0.999861351156172
problem: null
provenance:
  command: 'swimmer study efficiency --work absolute --budget efficiency=100x300 --robot config/robots/eel12.yaml
    --out studies_eel12 --no-progress  # run efficiency/absolute_v0.60'
  seed: 5001
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.7871409100944762
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.6
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 125.14
