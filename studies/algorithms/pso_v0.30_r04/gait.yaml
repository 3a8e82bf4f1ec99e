gait:
  gait: exponential
  period: 1.3135420034594056
  ramp_time: 1.0
  wavelength: 1.4406899807465123
  offset: 0.0
  amplitude: 5.787952870596524e-05
  exponent: 9.999889060346964
metrics:
  steady:
    speed: 0.30034470712625233
    power_abs: 0.10219818889356636
    power_net: 0.041098446672887014
    te_abs: 2.9388456916691976
    te_net: 7.307933302608058
    strouhal: 0.3505329178770884
    t_steady: .nan
    joint_power_peak: 0.0639966272440631
    tail_amplitude: 0.13829063021769203
    turn_rate: 2.1562534576561983e-07
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 5.402641154485462e-07
    power_abs_total: 0.08099556011341227
    frequency: 0.7613003599171958
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.30_r04'
  seed: 4
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.9388456916691976
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 26.08
