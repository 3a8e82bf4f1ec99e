gait:
  gait: spline
  period: 3.6336575195698755
  ramp_time: 1.0
  wavelength: 1.5052487740372018
  offset: 0.0
  nodes:
  - 0.07757443365185125
  - 6.855073614929054e-06
  - 0.002720188714901714
  - 0.03754413887417275
  - 0.4643178194463606
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.09999997508783139
    power_abs: 0.0034771519978634715
    power_net: 0.0014636798699146575
    te_abs: 28.759161276031694
    te_net: 68.32093352056694
    strouhal: 0.342931347489524
    t_steady: .nan
    joint_power_peak: 0.002880344690962243
    tail_amplitude: 0.12460947590722339
    turn_rate: -9.730402387886017e-08
    converged: true
    cycles: 6.6875
    status: limit_cycle
    residual: 6.799419523531735e-07
    power_abs_total: 0.003045692056935932
    frequency: 0.27520480249288115
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/absolute_v0.10'
  seed: 1
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 28.759155069870037
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.1
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 110.69
