gait:
  gait: spline
  period: 1.0119688685514734
  ramp_time: 1.0
  wavelength: 0.7827881391122198
  offset: 0.0
  nodes:
  - 0.06519261224518891
  - 0.3243031566610099
  - 0.37977634934268123
  - 0.5960583503297885
  - 0.3032335955689799
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.7015209736808902
    power_abs: 6.660841362470314
    power_net: 0.6274638480430119
    te_abs: 0.10532017436018268
    te_net: 1.118026123527043
    strouhal: 0.42233504612923994
    t_steady: .nan
    joint_power_peak: 2.5614747985423576
    tail_amplitude: 0.29982299196467266
    turn_rate: 1.3275848445160393e-10
    converged: true
    cycles: 5.75
    status: limit_cycle
    residual: 5.722500405825718e-10
    power_abs_total: 0.6314795482884842
    frequency: 0.9881726909557944
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/power_abs_total_spline-a_v0.70'
  seed: 3001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 1.1109163797659645
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 44.73
