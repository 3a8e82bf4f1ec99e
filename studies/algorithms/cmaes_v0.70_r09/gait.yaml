gait:
  gait: exponential
  period: 1.0000000000000149
  ramp_time: 1.0
  wavelength: 1.493333333330529
  offset: 0.0
  amplitude: 0.040739128630068795
  exponent: 2.7023397920049765
metrics:
  steady:
    speed: 0.699999999911062
    power_abs: 2.587144069056398
    power_net: 1.424144496323653
    te_abs: 0.27056861977012786
    te_net: 0.4915231577400128
    strouhal: 0.4824250511069897
    t_steady: .nan
    joint_power_peak: 1.0048431593559972
    tail_amplitude: 0.3376975357319919
    turn_rate: 1.8438714938575909e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 3.972707519166982e-08
    power_abs_total: 1.4516553583113407
    frequency: 0.9999999999999851
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.70_r09'
  seed: 5009
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.27056861969102824
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 15.97
