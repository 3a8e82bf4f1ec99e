gait:
  gait: spline
  period: 1.0000037116367728
  ramp_time: 1.0
  wavelength: 1.131033076541502
  offset: 0.0
  nodes:
  - 0.28398850570394124
  - 0.057522119173158026
  - 0.19558885850974772
  - 0.40303017522510126
  - 0.21791535706187412
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.8000010036195688
    power_abs: 3.612169446010018
    power_net: 1.9051775031660338
    te_abs: 0.22147383049907735
    te_net: 0.41990890732759706
    strouhal: 0.4364172298611659
    t_steady: .nan
    joint_power_peak: 1.8683611225982462
    tail_amplitude: 0.3491355177452214
    turn_rate: -6.163084906800112e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 1.0633123299130822e-07
    power_abs_total: 2.114235518772222
    frequency: 0.9999962883770034
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/absolute_v0.80'
  seed: 7001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.2214738304990832
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 77.84
