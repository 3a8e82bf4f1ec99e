gait:
  gait: spline
  period: 1.6434643919767615
  ramp_time: 1.0
  wavelength: 0.553504723240968
  offset: 0.0
  nodes:
  - 3.747684944002683e-05
  - 0.08252564631833098
  - 0.21544953891756496
  - 0.477480189186442
  - 0.7908898162153178
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.30016955728841754
    power_abs: 0.5139181395067729
    power_net: 0.009671568354637781
    te_abs: 0.5840804871696139
    te_net: 31.036285562152703
    strouhal: 0.3524774955170481
    t_steady: .nan
    joint_power_peak: 0.23868785965550518
    tail_amplitude: 0.17388348571697998
    turn_rate: 1.1677162712851683e-09
    converged: true
    cycles: 7.0
    status: limit_cycle
    residual: 4.191704856052681e-09
    power_abs_total: 0.0450357937479407
    frequency: 0.6084707431946235
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/power_abs_total_spline-a_net_v0.30'
  seed: 4001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 31.036285562152703
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.3
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 52.52
