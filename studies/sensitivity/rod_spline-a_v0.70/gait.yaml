gait:
  gait: spline
  period: 1.0022282805288634
  ramp_time: 1.0
  wavelength: 1.125097723892104
  offset: 0.0
  nodes:
  - 0.19254210109219005
  - 0.04825152940765354
  - 0.09895032600090008
  - 0.34658181496811
  - 0.28470347705185955
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.7001614403843014
    power_abs: 1.9657330440562617
    power_net: 0.9931201813170638
    te_abs: 0.3561833802923353
    te_net: 0.7050117936942495
    strouhal: 0.41198058382769265
    t_steady: .nan
    joint_power_peak: 1.095628160362576
    tail_amplitude: 0.28909567300602673
    turn_rate: 2.170163994758243e-10
    converged: true
    cycles: 6.75
    status: limit_cycle
    residual: 3.8994363632449464e-10
    power_abs_total: 1.1611016483758814
    frequency: 0.9977766736659162
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/rod_spline-a_v0.70'
  seed: 3001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 0.35618338029233554
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 41.61
