gait:
  gait: spline-ap
  period: 1.8787458582588903
  ramp_time: 1.0
  nodes:
  - 0.48638026117980737
  - 0.0411068704069423
  - 0.0030276730150116627
  - 0.005181753629626755
  - 0.054658831014996474
  phase_nodes:
  - 1.5801745798303077
  - 2.392464329895786
  - 2.942899057705574
  - 4.337583820289541
  - 4.991763568614894
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.20022941457419507
    power_abs: 0.02811210229686886
    power_net: 0.011891599235587575
    te_abs: 7.122534361170731
    te_net: 16.83788787423776
    strouhal: 0.01608266062358924
    t_steady: .nan
    joint_power_peak: 0.0242670790773176
    tail_amplitude: 0.006049978221862151
    turn_rate: -1.0505775607575475e-07
    converged: true
    cycles: 7.5
    status: limit_cycle
    residual: 2.5655286628755326e-07
    power_abs_total: 0.023614329815108692
    frequency: 0.5322699691414039
problem: null
provenance:
  command: 'swimmer study parameterizations --out /work/rerun/studies --no-progress  # run parameterizations/spline-ap_v0.20'
  seed: 6001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 7.122534361170816
  objective: efficiency
  parameterization: spline-ap
  desired_speed: 0.2
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 45.62
