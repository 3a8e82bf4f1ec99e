gait:
  gait: flapping
  period: 1.0114565932764645
  ramp_time: 1.0
  amplitudes:
  - 0.5437723156867956
  - 0.3995776331157649
  - 0.02952174768757917
  - 0.032015746624311246
  - 0.19066703084723854
  phases:
  - 1.1496546809461536
  - 2.0055183565843824
  - 2.8086487872881785
  - 3.0734332629539787
  - 3.088559832959608
  offsets:
  - 0.04243671405487944
  - -0.05565849131711022
  - -0.04547468944604061
  - 0.8292102071114636
  - 1.5707002054665535
metrics:
  steady:
    speed: 0.5000029585034548
    power_abs: 2.7861187950337905
    power_net: 1.391924708292981
    te_abs: 0.179462182084519
    te_net: 0.3592169572998276
    strouhal: 0.5525599118748957
    t_steady: .nan
    joint_power_peak: 2.051775546226506
    tail_amplitude: 0.2794468365021415
    turn_rate: 6.4317653173771e-07
    converged: true
    cycles: 3.125
    status: limit_cycle
    residual: 7.402420327912965e-07
    power_abs_total: 1.658446108772562
    frequency: 0.9886731735670904
problem: null
provenance:
  command: 'swimmer study parameterizations --out /work/rerun/studies --no-progress  # run parameterizations/flapping_v0.50'
  seed: 4001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.179462182084519
  objective: efficiency
  parameterization: flapping
  desired_speed: 0.5
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 25.77
