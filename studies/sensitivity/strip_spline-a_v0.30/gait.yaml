gait:
  gait: spline
  period: 1.2282560770336437
  ramp_time: 1.0
  wavelength: 1.5542358979271063
  offset: 0.0
  nodes:
  - 0.052365294558318135
  - 0.003661765839927359
  - 0.006628912567797716
  - 0.035950758200313696
  - 0.4784222381200657
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.3006972006494722
    power_abs: 0.09786896580723443
    power_net: 0.04549793391174119
    te_abs: 3.0724469004989197
    te_net: 6.609029790952207
    strouhal: 0.34669347403824624
    t_steady: .nan
    joint_power_peak: 0.0745194954848371
    tail_amplitude: 0.12804539772020118
    turn_rate: -1.7395705412173557e-12
    converged: true
    cycles: 9.25
    status: limit_cycle
    residual: 4.727582599207049e-12
    power_abs_total: 0.08293834271384007
    frequency: 0.8141624688030007
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/strip_spline-a_v0.30'
  seed: 2001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 3.07244690049892
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 79.27
