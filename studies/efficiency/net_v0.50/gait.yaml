gait:
  gait: spline
  period: 1.0676359471019181
  ramp_time: 1.0
  wavelength: 0.5817593729615663
  offset: 0.0
  nodes:
  - 1.973168295419581e-05
  - 0.1740777746643204
  - 0.33792656086356737
  - 0.6379982356668744
  - 0.8563080049765378
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.5000008026813269
    power_abs: 3.267138951598245
    power_net: 0.04205776797169192
    te_abs: 0.15303934423625676
    te_net: 11.888429338852825
    strouhal: 0.3991571115704649
    t_steady: .nan
    joint_power_peak: 1.3868957757585418
    tail_amplitude: 0.21307758249324377
    turn_rate: 4.833033115298319e-07
    converged: true
    cycles: 4.5
    status: limit_cycle
    residual: 7.961420148354197e-07
    power_abs_total: 0.27418296722951185
    frequency: 0.9366488667925477
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/net_v0.50'
  seed: 14001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 11.888429338851878
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.5
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 92.08
