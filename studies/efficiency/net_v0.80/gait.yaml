gait:
  gait: spline
  period: 1.000006559915651
  ramp_time: 1.0
  wavelength: 0.8191412511111038
  offset: 0.0
  nodes:
  - 0.3402304186670437
  - 0.1924321766752953
  - 0.38362991787175216
  - 0.5266886058620159
  - 0.21007823659586716
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.8000218760362969
    power_abs: 6.088979467962059
    power_net: 1.204139469408278
    te_abs: 0.13138849954178922
    te_net: 0.6643930344957738
    strouhal: 0.413755392548388
    t_steady: .nan
    joint_power_peak: 3.005291177980909
    tail_amplitude: 0.33101553678645196
    turn_rate: -1.2590618316942387e-07
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 2.3470527573637318e-07
    power_abs_total: 1.3990593439925252
    frequency: 0.9999934401273813
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/net_v0.80'
  seed: 17001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.6643930344957676
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.8
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 90.51
