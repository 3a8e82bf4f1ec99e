gait:
  gait: spline
  period: 1.0000064476837212
  ramp_time: 1.0
  wavelength: 0.7480572683451217
  offset: 0.0
  nodes:
  - 0.3146265629480535
  - 0.2437297803234446
  - 0.38791276896029586
  - 0.5656312999027676
  - 0.392927975153556
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.7000022644838083
    power_abs: 6.081274231979544
    power_net: 0.3788250626676203
    te_abs: 0.11510782736991411
    te_net: 1.847824585719102
    strouhal: 0.3964044359884007
    t_steady: .nan
    joint_power_peak: 2.3693256573333175
    tail_amplitude: 0.2774857919723953
    turn_rate: -1.5243800973820955e-07
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 3.6803022478608836e-07
    power_abs_total: 0.9050645643510191
    frequency: 0.9999935523578513
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/net_v0.70'
  seed: 16001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 1.8478245857190614
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.7
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 93.17
