gait:
  gait: spline-ap
  period: 1.0015247302341461
  ramp_time: 1.0
  nodes:
  - 0.4893613670032673
  - 0.14284060941831528
  - 0.010744463669770816
  - 0.02148573391002164
  - 0.16318191966569112
  phase_nodes:
  - 2.3584028406693034
  - 3.441048893990866
  - 4.308544906743179
  - 6.177450143790769
  - 0.38878934929039916
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.5000473973019325
    power_abs: 0.510862307514307
    power_net: 0.2211049559957005
    te_abs: 0.9788300877686663
    te_net: 2.2615838484943604
    strouhal: 0.023218925721848478
    t_steady: .nan
    joint_power_peak: 0.3385632618268005
    tail_amplitude: 0.011628266352371103
    turn_rate: -1.0863319831409101e-07
    converged: true
    cycles: 6.5
    status: limit_cycle
    residual: 2.3310844577161377e-08
    power_abs_total: 0.3474847775612644
    frequency: 0.9984775910288409
problem: null
provenance:
  command: 'swimmer study parameterizations --out /work/rerun/studies --no-progress  # run parameterizations/spline-ap_v0.50'
  seed: 7001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.9788300877686232
  objective: efficiency
  parameterization: spline-ap
  desired_speed: 0.5
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 62.08
