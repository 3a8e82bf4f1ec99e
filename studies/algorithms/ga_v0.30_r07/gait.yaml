gait:
  gait: exponential
  period: 1.8888888888888888
  ramp_time: 1.0
  wavelength: 1.5777777777777775
  offset: 0.0
  amplitude: 0.007936507936507936
  exponent: 4.409448818897638
metrics:
  steady:
    speed: 0.30066345599789873
    power_abs: 0.145506376106285
    power_net: 0.06863365592161597
    te_abs: 2.066324954572983
    te_net: 4.380699992745187
    strouhal: 0.40028493429668044
    t_steady: .nan
    joint_power_peak: 0.0597326841467832
    tail_amplitude: 0.22732976437800445
    turn_rate: 1.9667746231633032e-07
    converged: true
    cycles: 4.5
    status: limit_cycle
    residual: 8.627646542997457e-07
    power_abs_total: 0.0906158604431685
    frequency: 0.5294117647058824
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/ga_v0.30_r07'
  seed: 2007
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.066324954572983
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 11.35
