gait:
  gait: flapping
  period: 2.3598028928746055
  ramp_time: 1.0
  amplitudes:
  - 0.63824258636998
  - 0.23368828224031007
  - 0.00028896081027724775
  - 0.15442970390767222
  - 0.023292624288307827
  phases:
  - 0.8904951983391837
  - 1.7495787525575746
  - 2.0080860230423996
  - 2.422339879917467
  - 2.964625900143256
  offsets:
  - 0.041807626967767554
  - -0.10613360086324278
  - 0.1553919095960771
  - 0.6882911891104961
  - 1.5697531414522956
metrics:
  steady:
    speed: 0.20012065961304096
    power_abs: 0.1770028843688881
    power_net: 0.08988772475151426
    te_abs: 1.1306067713335877
    te_net: 2.2263402501982865
    strouhal: 0.551830591097552
    t_steady: 9.439211571498422
    joint_power_peak: 0.08962062951387444
    tail_amplitude: 0.26059940937640935
    turn_rate: 9.695431552981437e-07
    converged: true
    cycles: 4
    frequency: 0.42376420633243866
provenance:
  command: 'swimmer study parameterizations --out studies  # run parameterizations/flapping_v0.20'
  seed: 3001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 1.1306067713335877
  objective: efficiency
  parameterization: flapping
  desired_speed: 0.2
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 135.9
