gait:
  gait: spline
  period: 1.0000085483944203
  ramp_time: 1.0
  wavelength: 0.9052563592947444
  offset: 0.0
  nodes:
  - 0.3667558447483066
  - 0.19709059673652035
  - 0.42400468433770305
  - 0.5307946912273647
  - 0.1108423101204973
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.900001376041689
    power_abs: 8.074628047757512
    power_net: 3.03913701144136
    te_abs: 0.11146041287829196
    te_net: 0.29613715099170496
    strouhal: 0.4563384671355591
    t_steady: .nan
    joint_power_peak: 4.128536586499206
    tail_amplitude: 0.41070875923321176
    turn_rate: 1.3908956185159976e-08
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 6.538478216574389e-08
    power_abs_total: 3.226763584126573
    frequency: 0.9999914516786541
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/net_v0.90'
  seed: 18001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.29613715099170884
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.9
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 96.39
