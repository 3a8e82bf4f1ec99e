gait:
  gait: spline
  period: 1.2279563259830613
  ramp_time: 1.0
  wavelength: 1.6396520229811191
  offset: 0.0
  nodes:
  - 0.05190405487309507
  - 0.005746706376436903
  - 0.001074727113567999
  - 0.04698456695261196
  - 0.4374472427607645
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.30036782549326246
    power_abs: 0.09585810383497403
    power_net: 0.03901378546037281
    te_abs: 3.1334630404369905
    te_net: 7.6990177176821994
    strouhal: 0.34081427041590756
    t_steady: .nan
    joint_power_peak: 0.07439392044383673
    tail_amplitude: 0.1257054486252836
    turn_rate: -2.467696592570399e-12
    converged: true
    cycles: 9.25
    status: limit_cycle
    residual: 6.415447524750036e-12
    power_abs_total: 0.08131131657806545
    frequency: 0.8143612104440547
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/rod_spline-a_v0.30'
  seed: 2001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 3.133463040436985
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 57.02
