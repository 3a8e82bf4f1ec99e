gait:
  gait: exponential
  period: 1.4479803657625971
  ramp_time: 1.0
  wavelength: 1.2805587210215463
  offset: 0.0
  amplitude: 0.00015970404836898464
  exponent: 9.008902382164232
metrics:
  steady:
    speed: 0.3000049916595587
    power_abs: 0.11083273027595884
    power_net: 0.04959733074846046
    te_abs: 2.706826682989636
    te_net: 6.048813255315581
    strouhal: 0.376750986768202
    t_steady: 15.927784023388568
    joint_power_peak: 0.06672288034635442
    tail_amplitude: 0.16366113257682574
    turn_rate: -2.2244237311352412e-05
    converged: true
    cycles: 11
    frequency: 0.6906170992680121
provenance:
  command: 'swimmer study algorithms --budget algorithms=100x300x10 --out studies  # run algorithms/cmaes_v0.30_r02'
  seed: 4002
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.706826682989636
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 65.71
