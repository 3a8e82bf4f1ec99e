gait:
  gait: spline
  period: 1.336540387945121
  ramp_time: 1.0
  wavelength: 0.5867956695296519
  offset: 0.0
  nodes:
  - 2.645268685157972e-05
  - 0.17744764525872955
  - 0.3381512161167804
  - 0.6336993915397775
  - 0.8494989899130427
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.40000263587718526
    power_abs: 1.6747787798094564
    power_net: 0.022052725740428318
    te_abs: 0.23883908770488155
    te_net: 18.13846689907713
    strouhal: 0.40034878857772793
    t_steady: 10.692323103560968
    joint_power_peak: 0.7027270441993726
    tail_amplitude: 0.21403434049090753
    turn_rate: 6.483508531586978e-05
    converged: true
    cycles: 8
    frequency: 0.7482003604376379
provenance:
  command: 'swimmer study efficiency --work net --out out/studies --no-progress  # run efficiency/net_v0.40'
  seed: 13001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 18.138466899077144
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.4
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 195.51
