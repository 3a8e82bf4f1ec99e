gait:
  gait: spline-ap
  period: 1.9339263391549475
  ramp_time: 1.0
  nodes:
  - 0.5217659623136826
  - 0.045796842043471994
  - 0.004017784686792449
  - 0.003963212509614553
  - 0.042786823323314176
  phase_nodes:
  - 2.832831783349453
  - 3.7584518218941136
  - 4.400411558128926
  - 5.7254543965681455
  - 6.143485241082898
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.20000841489127474
    power_abs: 0.02981558357791188
    power_net: 0.01328913104528121
    te_abs: 6.70818380490952
    te_net: 15.05052619390754
    strouhal: 0.026401600688257233
    t_steady: 23.20711606985937
    joint_power_peak: 0.025718158701066536
    tail_amplitude: 0.010212179847212422
    turn_rate: 1.1431543389434595e-05
    converged: true
    cycles: 12
    frequency: 0.5170827759846128
provenance:
  command: 'swimmer study parameterizations --out studies  # run parameterizations/spline-ap_v0.20'
  seed: 6001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 6.70818380490986
  objective: efficiency
  parameterization: spline-ap
  desired_speed: 0.2
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 208.75
