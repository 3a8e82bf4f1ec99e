gait:
  gait: spline
  period: 1.0009495329586702
  ramp_time: 1.0
  wavelength: 1.0380586264581584
  offset: 0.0
  nodes:
  - 0.09794812845165901
  - 0.016774389658837235
  - 0.016330904923761387
  - 0.14326637244895224
  - 0.38542674695598894
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.40000696280499803
    power_abs: 0.16393782916298744
    power_net: 0.08248136345812533
    te_abs: 2.439991824018299
    te_net: 4.849664773159044
    strouhal: 0.40195230718708186
    t_steady: .nan
    joint_power_peak: 0.08094716405402837
    tail_amplitude: 0.1609363910332339
    turn_rate: 9.598302433672906e-11
    converged: true
    cycles: 7.0
    status: limit_cycle
    residual: 1.9431135087956065e-10
    frequency: 0.9990513677988705
problem: null
provenance:
  command: 'swimmer study efficiency --work absolute --budget efficiency=100x300 --robot config/robots/eel12.yaml
    --out studies_eel12 --no-progress  # run efficiency/absolute_v0.40'
  seed: 3001
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.439991824018301
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.4
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 157.31
