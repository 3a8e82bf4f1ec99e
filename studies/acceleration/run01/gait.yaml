gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.5511762336278648
  wavelength: 1.3135863095951317
  offset: 0.0
  nodes:
  - 0.4713002112920014
  - 0.3062777138559603
  - 0.5027069301036099
  - 0.5882217121464783
  - 0.09478513032729824
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.7542807792284543
    accel_peak: 3.2438477886546346
    window_speed_peak: 1.1314211688426814
    window_speed_end: 1.1314211688426814
    window_power_avg: 21.2732832442922
    window_power_peak: 37.657334840430984
    window_joint_power_peak: 9.999874317584643
  steady:
    speed: 1.0199402393021384
    power_abs: 23.50386538075537
    power_net: 15.24010438568561
    te_abs: 0.04339457458504893
    te_net: 0.0669247541545795
    strouhal: 0.6911800303202122
    t_steady: 4.0
    joint_power_peak: 10.54472353397521
    tail_amplitude: 0.7049623255256565
    turn_rate: 0.00030558362379784487
    converged: true
    cycles: 4
    frequency: 1.0
provenance:
  command: 'swimmer study acceleration --out out/studies --budget acceleration=200x600x1 --no-progress  #
    run acceleration/run01'
  seed: 1
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.7542807792284543
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 82.39
