gait:
  gait: spline
  period: 4.999999635151015
  ramp_time: 1.0
  wavelength: 0.5489811435711885
  offset: 0.0
  nodes:
  - 1.1161454125423528e-06
  - 0.12575295662966124
  - 0.2821825678413867
  - 0.5767065131012861
  - 0.8784024506429698
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.10000025186570571
    power_abs: 0.02385645104509865
    power_net: 0.0003606978378891819
    te_abs: 4.1917488765057085
    te_net: 277.2410626326766
    strouhal: 0.37953101842179016
    t_steady: 39.99999708120812
    joint_power_peak: 0.010749855017431692
    tail_amplitude: 0.1897659733179485
    turn_rate: 6.61424046559197e-06
    converged: true
    cycles: 8
    frequency: 0.20000001459396047
provenance:
  command: 'swimmer study efficiency --work net --out out/studies --no-progress  # run efficiency/net_v0.10'
  seed: 10001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 277.2410626326771
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.1
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 389.64
