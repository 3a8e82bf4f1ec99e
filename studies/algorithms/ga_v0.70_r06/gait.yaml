gait:
  gait: exponential
  period: 1.0
  ramp_time: 1.0
  wavelength: 1.7555555555555555
  offset: 0.0
  amplitude: 0.047619047619047616
  exponent: 2.3622047244094486
metrics:
  steady:
    speed: 0.7016958913545822
    power_abs: 2.7911051135515756
    power_net: 1.6737114825232604
    te_abs: 0.2514043229499518
    te_net: 0.41924543069795805
    strouhal: 0.47725495738756757
    t_steady: .nan
    joint_power_peak: 1.038993328861386
    tail_amplitude: 0.33488784272746236
    turn_rate: 2.5475063500325287e-08
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 6.078659674101538e-08
    power_abs_total: 1.8063221963592389
    frequency: 1.0
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/ga_v0.70_r06'
  seed: 3006
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2514043229499518
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 17.55
