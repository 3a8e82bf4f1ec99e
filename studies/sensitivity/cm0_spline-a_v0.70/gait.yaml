gait:
  gait: spline
  period: 1.0038132028832185
  ramp_time: 1.0
  wavelength: 1.1093326831710641
  offset: 0.0
  nodes:
  - 0.20312837217923055
  - 0.04829633077225381
  - 0.11335876552815535
  - 0.34056670617898643
  - 0.33627720505465886
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.7007373405762335
    power_abs: 1.866080115590209
    power_net: 0.9341691745484387
    te_abs: 0.3755129989982249
    te_net: 0.7501182437484708
    strouhal: 0.41814560014934665
    t_steady: .nan
    joint_power_peak: 1.0423988631125876
    tail_amplitude: 0.29412754329835644
    turn_rate: 1.4159731406983343e-10
    converged: true
    cycles: 6.75
    status: limit_cycle
    residual: 2.514831659201695e-10
    power_abs_total: 1.025749510522799
    frequency: 0.9962012823976951
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/cm0_spline-a_v0.70'
  seed: 3001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 0.3755129989982246
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 41.33
