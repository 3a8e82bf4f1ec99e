gait:
  gait: spline
  period: 1.0000019267312026
  ramp_time: 1.0
  wavelength: 0.9844054830571591
  offset: 0.0
  nodes:
  - 0.15800127776820067
  - 0.024628574704603435
  - 0.05830166244513133
  - 0.22759569997337933
  - 0.3208429350309996
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.5000055989525468
    power_abs: 0.370940384757117
    power_net: 0.19567153027145873
    te_abs: 1.3479405842530159
    te_net: 2.555331367107314
    strouhal: 0.4223099011077077
    t_steady: .nan
    joint_power_peak: 0.17803488728805603
    tail_amplitude: 0.21115772189033777
    turn_rate: 2.309153025491506e-10
    converged: true
    cycles: 6.75
    status: limit_cycle
    residual: 4.82122673819793e-10
    frequency: 0.9999980732725097
problem: null
provenance:
  command: 'swimmer study efficiency --work absolute --budget efficiency=100x300 --robot config/robots/eel12.yaml
    --out studies_eel12 --no-progress  # run efficiency/absolute_v0.50'
  seed: 4001
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 1.347940584253016
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.5
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 96.54
