gait:
  gait: spline
  period: 4.996624601082374
  ramp_time: 1.0
  wavelength: 0.5517169394462287
  offset: 0.0
  nodes:
  - 0.00047286241687663727
  - 0.11938129934295748
  - 0.26305706024697323
  - 0.5393867708489828
  - 0.8281246908155702
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.10004770497873407
    power_abs: 0.021626456529333427
    power_net: 0.000348921433101085
    te_abs: 4.626171876240225
    te_net: 286.7341913895829
    strouhal: 0.3628391126809783
    t_steady: .nan
    joint_power_peak: 0.009784551466354437
    tail_amplitude: 0.18138357140087574
    turn_rate: -3.3509108778989335e-08
    converged: true
    cycles: 5.5
    status: limit_cycle
    residual: 2.725018368263215e-07
    power_abs_total: 0.0017441126617443747
    frequency: 0.20013510716482064
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/net_v0.10'
  seed: 10001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 286.7341913895763
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.1
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 68.4
