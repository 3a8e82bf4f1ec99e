gait:
  gait: spline
  period: 1.050445053471488
  ramp_time: 1.0
  wavelength: 0.9543870238872384
  offset: 0.0
  nodes:
  - 0.020331579289849407
  - 0.13157101970145973
  - 0.16625760213314983
  - 0.34411068766983555
  - 0.600963594698946
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.7006978678672278
    power_abs: 1.4011692195350722
    power_net: 0.9465275842386097
    te_abs: 0.5000808311359631
    te_net: 0.740282564961772
    strouhal: 0.3426476092171217
    t_steady: .nan
    joint_power_peak: 0.6137897524571734
    tail_amplitude: 0.2522039256466504
    turn_rate: 2.1277109757988565e-10
    converged: true
    cycles: 6.75
    status: limit_cycle
    residual: 1.6525299826688701e-09
    power_abs_total: 0.9465275842386097
    frequency: 0.9519774467928824
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/link_frame_spline-a_v0.70'
  seed: 3001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 0.5000808311359634
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 45.53
