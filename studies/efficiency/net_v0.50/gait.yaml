gait:
  gait: spline
  period: 1.0684718107833644
  ramp_time: 1.0
  wavelength: 0.5835290214975326
  offset: 0.0
  nodes:
  - 0.00021380944576577802
  - 0.1761984549748612
  - 0.3432841300463133
  - 0.6491713525846636
  - 0.8676945825809388
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.5000067914591837
    power_abs: 3.3853475960663006
    power_net: 0.04308829038221927
    te_abs: 0.14769732716373957
    te_net: 11.604238344659771
    strouhal: 0.4078582402606666
    t_steady: 8.547774486266915
    joint_power_peak: 1.4334362222745576
    tail_amplitude: 0.21789547587337665
    turn_rate: 7.082055999363105e-05
    converged: true
    cycles: 8
    frequency: 0.93591612797612
provenance:
  command: 'swimmer study efficiency --work net --out out/studies --no-progress  # run efficiency/net_v0.50'
  seed: 14001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 11.60423834465978
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.5
  work: net
  swimmer_ros_version: 0.1.0
  compute_seconds: 253.17
