gait:
  gait: spline
  period: 1.2450642145596627
  ramp_time: 1.0
  wavelength: 1.3868180286623673
  offset: 0.0
  nodes:
  - 0.0979804674634761
  - 0.00520372298243001
  - 0.004879082276560304
  - 0.03966968316069132
  - 0.5006036081084296
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.300083801113005
    power_abs: 0.09578493778328481
    power_net: 0.0416829238748363
    te_abs: 3.1328913298659766
    te_net: 7.199202292384378
    strouhal: 0.3504199998488684
    t_steady: .nan
    joint_power_peak: 0.07884458281140924
    tail_amplitude: 0.13092518260362485
    turn_rate: 2.4532629207061883e-12
    converged: true
    cycles: 9.25
    status: limit_cycle
    residual: 5.6589286362460116e-12
    power_abs_total: 0.08139467378384779
    frequency: 0.8031714254623135
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/default_spline-a_v0.30'
  seed: 2001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 3.1328913298659757
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 40.04
