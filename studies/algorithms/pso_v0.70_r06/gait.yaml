gait:
  gait: exponential
  period: 1.000030361079884
  ramp_time: 1.0
  wavelength: 1.4803880040711979
  offset: 0.0
  amplitude: 0.04145264814633497
  exponent: 2.680868606607614
metrics:
  steady:
    speed: 0.7000157418248346
    power_abs: 2.5883305688022906
    power_net: 1.4008925762954318
    te_abs: 0.27045067205181444
    te_net: 0.49969266285640557
    strouhal: 0.4808742317987573
    t_steady: .nan
    joint_power_peak: 1.0126487998662306
    tail_amplitude: 0.3366297522295591
    turn_rate: 1.3895367831494075e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 4.191735618233581e-08
    power_abs_total: 1.4281281637892578
    frequency: 0.9999696398418833
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.70_r06'
  seed: 1006
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.27045067205181444
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 13.49
