gait:
  gait: spline
  period: 1.0003954450590236
  ramp_time: 1.0
  wavelength: 0.9675622587734524
  offset: 0.0
  nodes:
  - 0.2788647613715797
  - 0.06974416315253551
  - 0.20566530279887604
  - 0.34899523109572517
  - 0.15853951407219372
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.7000946257321948
    power_abs: 1.4689598149932617
    power_net: 0.8631523041748808
    te_abs: 0.4765920882154331
    te_net: 0.8110904904568855
    strouhal: 0.46682481088233563
    t_steady: .nan
    joint_power_peak: 0.5409104293818134
    tail_amplitude: 0.326950781220844
    turn_rate: -2.3884912675796105e-11
    converged: true
    cycles: 5.75
    status: limit_cycle
    residual: 9.364928005625047e-11
    frequency: 0.9996047112559572
problem: null
provenance:
  command: swimmer optimize --robot config/robots/eel12.yaml --speed 0.70 --population 100 --iterations
    300 --seed 2 --no-progress --out studies_eel12/efficiency/absolute_v0.70_r02 --resume
  seed: 2
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.47659208821543336
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 73.79
