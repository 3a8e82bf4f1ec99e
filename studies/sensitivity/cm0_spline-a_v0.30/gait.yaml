gait:
  gait: spline
  period: 1.235074328057808
  ramp_time: 1.0
  wavelength: 1.2632329545946634
  offset: 0.0
  nodes:
  - 0.05037853764308474
  - 0.003883038139679191
  - 0.020871923186946854
  - 0.022790919015524352
  - 0.5424083039201095
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.3011216596152169
    power_abs: 0.08313773137131705
    power_net: 0.0385111958661859
    te_abs: 3.6219614686179114
    te_net: 7.8190680097683405
    strouhal: 0.34889503237256964
    t_steady: .nan
    joint_power_peak: 0.06429115296802931
    tail_amplitude: 0.12975672510141503
    turn_rate: 3.1627840646856576e-09
    converged: true
    cycles: 8.25
    status: limit_cycle
    residual: 7.123213175765028e-09
    power_abs_total: 0.06027042972155418
    frequency: 0.809667869603063
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/cm0_spline-a_v0.30'
  seed: 2001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 3.6219614686179082
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 49.66
