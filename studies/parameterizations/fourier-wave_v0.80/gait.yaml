gait:
  gait: fourier-wave
  period: 1.0002764251435263
  ramp_time: 1.0
  amplitudes:
  - 0.3895256507732988
  - 0.016024840695022788
  - 0.307217997727939
  - 0.19856119641705228
  - 0.12768244599167242
  - 0.15954509178815382
  - 0.5575777225568934
  - 0.34115510853226316
  - 0.22736604110976608
  phases:
  - 3.083418478410138
  - 1.1732144996374028
  - 1.7926827906780232
  - 0.30849510839700056
  - 6.245399863905424
  - 6.1340326849500855
  - 5.680626011464586
  - 5.128598449848135
  - 4.548735775371463
metrics:
  steady:
    speed: 0.8000918149230438
    power_abs: 3.6822672010373463
    power_net: 2.1765195072368044
    te_abs: 0.21728238914808973
    te_net: 0.3676014904818375
    strouhal: 0.44795449458112163
    t_steady: 7.0019349760046845
    joint_power_peak: 1.920697681554958
    tail_amplitude: 0.35850379664977483
    turn_rate: 1.3212057794326696e-05
    converged: true
    cycles: 7
    frequency: 0.9997236512462176
provenance:
  command: 'swimmer study parameterizations --out studies  # run parameterizations/fourier-wave_v0.80'
  seed: 2001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.21728238914808973
  objective: efficiency
  parameterization: fourier-wave
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 307.04
