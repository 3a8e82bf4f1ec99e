gait:
  gait: spline
  period: 1.429022148862976
  ramp_time: 1.0
  wavelength: 2.9657241050979835
  offset: 0.0
  nodes:
  - 0.9190043542270071
  - 0.7922094823606225
  - 0.7056461733393791
  - 0.6401887361435143
  - 0.4140740397596805
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.7000427993509039
    power_abs: 17.513800039028627
    power_net: 14.396599969078334
    te_abs: 0.03997092565810352
    te_net: 0.0486255644287184
    strouhal: 0.5780525650293513
    t_steady: .nan
    joint_power_peak: 5.230141742879094
    tail_amplitude: 0.5782702974441308
    turn_rate: -8.816042228444067e-11
    converged: true
    cycles: 4.25
    status: limit_cycle
    residual: 5.844624506209419e-10
    frequency: 0.6997792167151963
problem: null
provenance:
  command: 'swimmer study efficiency --work absolute --budget efficiency=100x300 --robot config/robots/eel12.yaml
    --out studies_eel12 --no-progress  # run efficiency/absolute_v0.70'
  seed: 6001
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.03997092565810348
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 64.68
