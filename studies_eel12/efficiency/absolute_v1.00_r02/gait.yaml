gait:
  gait: spline
  period: 1.000006507570972
  ramp_time: 1.0
  wavelength: 2.999997626943562
  offset: 0.0
  nodes:
  - 1.3149250057951773
  - 1.0878851912710832
  - 1.0807831212102974
  - 0.865003015575013
  - 9.631332209526292e-05
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 1.0000015000664717
    power_abs: 146.48106881833772
    power_net: 134.30413074550802
    te_abs: 0.006826830990062268
    te_net: 0.007445798535872048
    strouhal: 0.4279700595311984
    t_steady: .nan
    joint_power_peak: 97.27871318679833
    tail_amplitude: 0.42797348656444967
    turn_rate: 1.1662087010189677e-09
    converged: true
    cycles: 3.25
    status: limit_cycle
    residual: 6.669509546806135e-09
    frequency: 0.9999934924713761
problem: null
provenance:
  command: swimmer optimize --robot config/robots/eel12.yaml --speed 1.00 --population 100 --iterations
    300 --seed 2 --no-progress --out studies_eel12/efficiency/absolute_v1.00_r02 --resume
  seed: 2
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.006826830990062264
  objective: efficiency
  parameterization: spline-a
  desired_speed: 1.0
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 58.24
