gait:
  gait: fourier-wave
  period: 1.4215960599398343
  ramp_time: 1.0
  amplitudes:
  - 0.5908390920426375
  - 0.0005575303231434277
  - 0.0002500831006918187
  - 2.560751780667185e-05
  - 3.5263451823770676e-05
  - 0.0006169549548244466
  - 0.007098692358801411
  - 0.00056546014171811
  - 0.0338918070638905
  phases:
  - 2.4768137926143234
  - 2.7446469110723406
  - 3.78454323832001
  - 5.075942434958324
  - 0.055022835329965214
  - 4.478623935019058
  - 3.5880721677360996
  - 5.289738606769056
  - 5.370197656058352
metrics:
  steady:
    speed: 0.20004635627045678
    power_abs: 0.02483771391492566
    power_net: 0.009999829603996334
    te_abs: 8.054137226785734
    te_net: 20.004976503850646
    strouhal: 0.014913749244150941
    t_steady: .nan
    joint_power_peak: 0.04595968648364452
    tail_amplitude: 0.004241248247339208
    turn_rate: 1.9905141533690596e-08
    converged: true
    cycles: 7.3125
    status: limit_cycle
    residual: 1.4732957168402968e-08
    power_abs_total: 0.024190882381370953
    frequency: 0.703434701445587
problem: null
provenance:
  command: 'swimmer study parameterizations --out /work/rerun/studies --no-progress  # run parameterizations/fourier-wave_v0.20'
  seed: 1
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 8.054137226785734
  objective: efficiency
  parameterization: fourier-wave
  desired_speed: 0.2
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 70.12
