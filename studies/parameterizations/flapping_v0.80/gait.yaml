gait:
  gait: flapping
  period: 1.0085528982541627
  ramp_time: 1.0
  amplitudes:
  - 0.3296449040566721
  - 0.37961341360338396
  - 0.4422379792228535
  - 0.3475935356254311
  - 0.4316928531527167
  phases:
  - 0.05385403856872448
  - 6.281853538933974
  - 1.2384017716687945
  - 2.1884327092210976
  - 3.0477081640605133
  offsets:
  - -0.015970813724335776
  - -0.13046246213189855
  - 0.018775088888376364
  - -0.6959505953689848
  - -1.5631623729192496
metrics:
  steady:
    speed: 0.8000567069916222
    power_abs: 19.812030988825313
    power_net: 8.978626206798305
    te_abs: 0.04038236702955303
    te_net: 0.08910680638267879
    strouhal: 0.5770870254823607
    t_steady: .nan
    joint_power_peak: 12.704520510751335
    tail_amplitude: 0.4656512384376823
    turn_rate: -2.0196826712340948e-06
    converged: true
    cycles: 2.9375
    status: limit_cycle
    residual: 6.033078935641689e-07
    power_abs_total: 9.801305903154185
    frequency: 0.9915196334580287
problem: null
provenance:
  command: 'swimmer study parameterizations --out /work/rerun/studies --no-progress  # run parameterizations/flapping_v0.80'
  seed: 5001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.04038236702955303
  objective: efficiency
  parameterization: flapping
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 16.99
