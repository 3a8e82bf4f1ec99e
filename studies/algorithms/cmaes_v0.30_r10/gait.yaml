gait:
  gait: exponential
  period: 1.3592911281415732
  ramp_time: 1.0
  wavelength: 1.4024208055556928
  offset: 0.0
  amplitude: 8.282334722770235e-05
  exponent: 9.63261364485837
metrics:
  steady:
    speed: 0.30000454471031024
    power_abs: 0.10309501984015984
    power_net: 0.04282937756333201
    te_abs: 2.9099809590748618
    te_net: 7.004644049909249
    strouhal: 0.35591575852961566
    t_steady: .nan
    joint_power_peak: 0.06365912371619224
    tail_amplitude: 0.14514013858016478
    turn_rate: 9.148376625208827e-08
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 2.394262811598247e-07
    power_abs_total: 0.07960198013964848
    frequency: 0.7356775743598084
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.30_r10'
  seed: 4010
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.9099809590748618
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 16.08
