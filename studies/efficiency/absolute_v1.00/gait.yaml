gait:
  gait: spline
  period: 1.0000072924054932
  ramp_time: 1.0
  wavelength: 1.224178637751569
  offset: 0.0
  nodes:
  - 0.38307412929344586
  - 0.1671568709375935
  - 0.38511364350554744
  - 0.4959379533044355
  - 0.09270984750496924
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 1.000001211173285
    power_abs: 11.878261913126106
    power_net: 7.456943890609727
    te_abs: 0.08418750306122068
    te_net: 0.13410335733282802
    strouhal: 0.5249196966411089
    t_steady: .nan
    joint_power_peak: 5.070269071674161
    tail_amplitude: 0.5249241603417378
    turn_rate: 7.095722714224489e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 4.5326200168276174e-08
    power_abs_total: 7.875023511938414
    frequency: 0.9999927076476856
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/absolute_v1.00'
  seed: 9001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.08418750306122089
  objective: efficiency
  parameterization: spline-a
  desired_speed: 1.0
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 82.77
