gait:
  gait: fourier-wave
  period: 1.0005144009893236
  ramp_time: 1.0
  amplitudes:
  - 0.4262910595068035
  - 0.45674519475668995
  - 0.0128403366964022
  - 0.09081253665392444
  - 0.0051202650094314146
  - 0.00411097755901383
  - 0.020237736267392024
  - 0.03642343949982584
  - 0.11326043612380737
  phases:
  - 2.842805014973456
  - 3.662837849045364
  - 4.209054921167772
  - 4.393565145211807
  - 5.3179385433215325
  - 6.044828041365721
  - 5.421737128301862
  - 0.1552457954780845
  - 0.7553057933120323
metrics:
  steady:
    speed: 0.5000050012141576
    power_abs: 0.5256034175232708
    power_net: 0.24717236009971047
    te_abs: 0.9512970892964564
    te_net: 2.022900137428203
    strouhal: 0.020891950163733637
    t_steady: 10.005144009893236
    joint_power_peak: 0.5622701763955658
    tail_amplitude: 0.010451453040647568
    turn_rate: 8.123719430213313e-05
    converged: true
    cycles: 10
    frequency: 0.9994858634830094
provenance:
  command: 'swimmer study parameterizations --out studies  # run parameterizations/fourier-wave_v0.50'
  seed: 1001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.9512970892964564
  objective: efficiency
  parameterization: fourier-wave
  desired_speed: 0.5
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 169.67
