gait:
  gait: spline
  period: 1.6137665671870143
  ramp_time: 1.0
  wavelength: 0.5548589745802087
  offset: 0.0
  nodes:
  - 5.2002349482229446e-05
  - 0.08416250159128796
  - 0.20837636461245837
  - 0.4545100004080777
  - 0.7655429833946077
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.30078654940172184
    power_abs: 0.493480648639949
    power_net: 0.009804854029727259
    te_abs: 0.6095204548156057
    te_net: 30.677310288329586
    strouhal: 0.3436108128858835
    t_steady: .nan
    joint_power_peak: 0.2298287008322188
    tail_amplitude: 0.1667884402417907
    turn_rate: 2.055051459805317e-09
    converged: true
    cycles: 7.0
    status: limit_cycle
    residual: 6.498580331960201e-09
    power_abs_total: 0.04367979581507773
    frequency: 0.6196683091180394
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/rod_spline-a_net_v0.30'
  seed: 4001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 30.677310288329615
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.3
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 35.43
