gait:
  gait: spline
  period: 1.002439422302856
  ramp_time: 1.0
  wavelength: 1.1395823724197949
  offset: 0.0
  nodes:
  - 0.20661482152953659
  - 0.022895260140086377
  - 0.11746703337176065
  - 0.32038685453550464
  - 0.35159657844266806
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.70006836040124
    power_abs: 1.9349983278563663
    power_net: 0.9801251421023998
    te_abs: 0.36179274696159097
    te_net: 0.7142642610917734
    strouhal: 0.4163923305954391
    t_steady: .nan
    joint_power_peak: 1.0844993421209725
    tail_amplitude: 0.29221419531773324
    turn_rate: 8.65834922689051e-11
    converged: true
    cycles: 6.75
    status: limit_cycle
    residual: 1.6634046709643945e-10
    power_abs_total: 1.119071986171498
    frequency: 0.9975665139971729
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/strip_spline-a_v0.70'
  seed: 3001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 0.3617927469615907
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 46.12
