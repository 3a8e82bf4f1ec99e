gait:
  gait: spline
  period: 1.0000039209382316
  ramp_time: 1.0
  wavelength: 1.2799946766410917
  offset: 0.0
  nodes:
  - 0.07308998146565072
  - 0.025767712728708647
  - 0.00479419667478146
  - 0.15658011925722878
  - 0.44626105189199616
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.5000000377441307
    power_abs: 0.5181252727478542
    power_net: 0.2486283223106338
    te_abs: 0.9650176589387405
    te_net: 2.0110341134805854
    strouhal: 0.37690932522242837
    t_steady: .nan
    joint_power_peak: 0.32856265852539424
    tail_amplitude: 0.18845541575647637
    turn_rate: 1.0790436987039252e-09
    converged: true
    cycles: 6.5
    status: limit_cycle
    residual: 1.2468944848097363e-09
    power_abs_total: 0.3668733212551267
    frequency: 0.999996079077142
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/absolute_v0.50'
  seed: 4001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.9650176589387384
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.5
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 74.17
