gait:
  gait: exponential
  period: 1.4114136946437406
  ramp_time: 1.0
  wavelength: 1.2757578363358621
  offset: 0.0
  amplitude: 0.00011350694262601867
  exponent: 9.382744648831338
metrics:
  steady:
    speed: 0.30017357217446794
    power_abs: 0.11026765089657276
    power_net: 0.04838601748848957
    te_abs: 2.7222269607975993
    te_net: 6.203725533846126
    strouhal: 0.37369189697723987
    t_steady: 15.525550641081146
    joint_power_peak: 0.06774740160050735
    tail_amplitude: 0.15832170613345903
    turn_rate: -2.6310567528656456e-05
    converged: true
    cycles: 11
    frequency: 0.7085094921460382
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/pso_v0.30_r08'
  seed: 8
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.7222269607975993
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 986.72
