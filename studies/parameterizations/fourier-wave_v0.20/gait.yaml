gait:
  gait: fourier-wave
  period: 1.9981532204527173
  ramp_time: 1.0
  amplitudes:
  - 0.4717404976522309
  - 0.2974808585066452
  - 0.0063075989122233925
  - 0.0013999326260574429
  - 0.001766093187760869
  - 9.690376002756258e-06
  - 0.0005587375665640711
  - 0.0012864908227599326
  - 0.09690245966449261
  phases:
  - 2.459213470766717
  - 3.1473110119494674
  - 3.7024067671810115
  - 3.3541767938983105
  - 3.6048167200382384
  - 4.2652763705579435
  - 0.2698699426415943
  - 0.2832718751908404
  - 5.629886560791257
metrics:
  steady:
    speed: 0.20016426244093716
    power_abs: 0.029917688896128017
    power_net: 0.014398196955637465
    te_abs: 6.690498826159084
    te_net: 13.902036696516012
    strouhal: 0.018045324986266986
    t_steady: 23.977838645432605
    joint_power_peak: 0.038965675057763265
    tail_amplitude: 0.007217387711177626
    turn_rate: 1.7270540457879103e-06
    converged: true
    cycles: 12
    frequency: 0.5004621216051851
provenance:
  command: 'swimmer study parameterizations --out studies  # run parameterizations/fourier-wave_v0.20'
  seed: 1
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 6.690498826159084
  objective: efficiency
  parameterization: fourier-wave
  desired_speed: 0.2
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 173.38
