gait:
  gait: flapping
  period: 1.8331085110238834
  ramp_time: 1.0
  amplitudes:
  - 0.7470711298109632
  - 0.2568566650094706
  - 0.002944629678440905
  - 0.011387732497428558
  - 0.37988259738493146
  phases:
  - 4.25938755903764
  - 5.430850143255247
  - 6.180889944620217
  - 0.04200273530465007
  - 5.742089802491762
  offsets:
  - 0.02484679788830562
  - -0.0749588424573411
  - -0.6427900437795394
  - -1.561040511983344
  - 1.3718421072921956
metrics:
  steady:
    speed: 0.20011754550329422
    power_abs: 0.411218679190902
    power_net: 0.21650821408640863
    te_abs: 0.486645076281646
    te_net: 0.9242953961249115
    strouhal: 0.740511026164063
    t_steady: .nan
    joint_power_peak: 0.3798843855589448
    tail_amplitude: 0.2716469735366196
    turn_rate: -2.766835367468201e-06
    converged: true
    cycles: 4.125
    status: limit_cycle
    residual: 1.893220067811864e-09
    power_abs_total: 0.2792947179347345
    frequency: 0.545521442940358
problem: null
provenance:
  command: 'swimmer study parameterizations --out /work/rerun/studies --no-progress  # run parameterizations/flapping_v0.20'
  seed: 3001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.486645076281646
  objective: efficiency
  parameterization: flapping
  desired_speed: 0.2
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 30.03
