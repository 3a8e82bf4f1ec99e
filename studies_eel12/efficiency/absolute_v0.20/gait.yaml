gait:
  gait: spline
  period: 1.3240500109628541
  ramp_time: 1.0
  wavelength: 1.183870878016894
  offset: 0.0
  nodes:
  - 0.0683719290054313
  - 0.00022500726717888933
  - 0.008759926527171944
  - 0.02466071583905231
  - 0.43276088655501416
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.20001197676808846
    power_abs: 0.01710202365779754
    power_net: 0.0073421418004417545
    te_abs: 11.695222785924196
    te_net: 27.241639048166345
    strouhal: 0.36861931996803415
    t_steady: .nan
    joint_power_peak: 0.012367877232718186
    tail_amplitude: 0.09761992843512612
    turn_rate: 2.156808649562916e-11
    converged: true
    cycles: 9.25
    status: limit_cycle
    residual: 5.695317827298956e-11
    frequency: 0.7552584809638695
problem: null
provenance:
  command: 'swimmer study efficiency --work absolute --budget efficiency=100x300 --robot config/robots/eel12.yaml
    --out studies_eel12 --no-progress  # run efficiency/absolute_v0.20'
  seed: 1001
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 11.695222785924223
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.2
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 112.77
