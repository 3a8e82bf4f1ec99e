gait:
  gait: spline
  period: 2.2166622209937876
  ramp_time: 1.0
  wavelength: 0.6607738677670244
  offset: 0.0
  nodes:
  - 0.09499495454750688
  - 0.45127294189481804
  - 0.5846706957766125
  - 0.7203794999044869
  - 0.17774201039721244
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.3002010088001076
    power_abs: 0.8586468658009425
    power_net: 0.047866815612568996
    te_abs: 0.34962103835327135
    te_net: 6.271589303744701
    strouhal: 0.37840431272817693
    t_steady: .nan
    joint_power_peak: 0.35252326011614804
    tail_amplitude: 0.2518069683705842
    turn_rate: -3.068173740589704e-12
    converged: true
    cycles: 6.75
    status: limit_cycle
    residual: 1.6165582420033856e-11
    power_abs_total: 0.053584494448372405
    frequency: 0.45112872431762463
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/power_abs_total_spline-a_v0.30'
  seed: 2001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 5.602385762719962
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 51.91
