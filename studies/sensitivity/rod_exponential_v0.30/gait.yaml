gait:
  gait: exponential
  period: 1.6838312114772613
  ramp_time: 1.0
  wavelength: 1.5407592421858667
  offset: 0.0
  amplitude: 0.0020916461068758896
  exponent: 5.9537831967701305
metrics:
  steady:
    speed: 0.3001946894210287
    power_abs: 0.12403093317468356
    power_net: 0.05685361602365167
    te_abs: 2.4203211387455936
    te_net: 5.280133620632762
    strouhal: 0.3820935399783453
    t_steady: .nan
    joint_power_peak: 0.058246888517030984
    tail_amplitude: 0.19313956797571613
    turn_rate: -2.1581576441342117e-10
    converged: true
    cycles: 7.0
    status: limit_cycle
    residual: 5.057866899551988e-10
    power_abs_total: 0.08377603710162082
    frequency: 0.5938837534212699
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/rod_exponential_v0.30'
  seed: 1
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 2.4203211387455936
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 42.99
