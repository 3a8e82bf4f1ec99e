gait:
  gait: spline
  period: 1.0000030037532708
  ramp_time: 1.0
  wavelength: 0.740233671641818
  offset: 0.0
  nodes:
  - 0.32120034697478056
  - 0.26085105883603366
  - 0.4064570370922111
  - 0.5871565310114115
  - 0.3888242958127548
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.7000106382482666
    power_abs: 6.418846388124976
    power_net: 0.3883063373387426
    te_abs: 0.1090555211826386
    te_net: 1.8027278232072887
    strouhal: 0.3999992792074949
    t_steady: 7.000021026272895
    joint_power_peak: 2.523080882089093
    tail_amplitude: 0.2800045917990672
    turn_rate: -9.368787448942705e-05
    converged: true
    cycles: 7
    frequency: 0.9999969962557518
provenance:
  command: 'swimmer study efficiency --work net --out out/studies --no-progress  # run efficiency/net_v0.70'
  seed: 16001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 1.8027278232072945
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.7
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 353.77
