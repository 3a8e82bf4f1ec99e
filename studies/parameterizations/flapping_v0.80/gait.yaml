gait:
  gait: flapping
  period: 1.1245920086225114
  ramp_time: 1.0
  amplitudes:
  - 0.4149948922311952
  - 0.7139421150347622
  - 1.417084793238546
  - 1.4580241416392077
  - 0.8403644300802293
  phases:
  - 0.9353971989236151
  - 1.0262573052146908
  - 2.9218133420423604
  - 4.531757619034289
  - 1.7793624432778865
  offsets:
  - -0.15179361115432896
  - -0.5509098493676015
  - 0.20872751258507927
  - -1.56848823460976
  - 1.570099197329687
metrics:
  steady:
    speed: 0.800218239938311
    power_abs: 66.93359154773982
    power_net: 23.464308967415146
    te_abs: 0.011955405670522879
    te_net: 0.03410363548526287
    strouhal: 0.6054341448469694
    t_steady: 3.3737760258675342
    joint_power_peak: 37.46605302400338
    tail_amplitude: 0.5448417130750461
    turn_rate: -7.829467640003397e-06
    converged: true
    cycles: 3
    frequency: 0.88921136939687
provenance:
  command: 'swimmer study parameterizations --out studies  # run parameterizations/flapping_v0.80'
  seed: 5001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.011955405670522879
  objective: efficiency
  parameterization: flapping
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 62.05
