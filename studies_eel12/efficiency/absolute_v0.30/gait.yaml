gait:
  gait: spline
  period: 1.0010614076925908
  ramp_time: 1.0
  wavelength: 1.1206900471404304
  offset: 0.0
  nodes:
  - 0.05727568524884576
  - 0.006074353435841389
  - 0.0033647462472488274
  - 0.052819678266260855
  - 0.44092520372107524
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.3000045567926587
    power_abs: 0.06003913069803705
    power_net: 0.02923665599683402
    te_abs: 4.996817130839425
    te_net: 10.261247278934555
    strouhal: 0.3841648302982191
    t_steady: .nan
    joint_power_peak: 0.03832705817911884
    tail_amplitude: 0.11537352815883187
    turn_rate: -4.796144612620776e-11
    converged: true
    cycles: 8.25
    status: limit_cycle
    residual: 9.54409661915197e-11
    frequency: 0.9989397176991996
problem: null
provenance:
  command: 'swimmer study efficiency --work absolute --budget efficiency=100x300 --robot config/robots/eel12.yaml
    --out studies_eel12 --no-progress  # run efficiency/absolute_v0.30'
  seed: 2001
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 4.9968171308394265
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 118.26
